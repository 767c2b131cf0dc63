# hoop_daemon: time, threads and the process shell. hoopd is its executable.
find_package(CLI11 REQUIRED)

# Lock-free channels and the real-time executor; the control socket; the service shell
# (sd_notify, signals). Each is its own library so its tests link only what they use.
add_subdirectory(rt)
add_subdirectory(control)
add_subdirectory(service)

add_library(hoop_daemon STATIC
  config_commands.cpp
  daemon_commands.cpp
  flight_log_file.cpp
  flight_runtime.cpp
  flight_tasks.cpp
  dds_telemetry.cpp
  flight_log_columns.cpp
  flight_log_reader.cpp
  log_writer.cpp
  logging.cpp
  service_loop.cpp
  session.cpp
  sim_world_task.cpp
  status_json.cpp
  virtual_scheduler.cpp
  virtual_trial.cpp
)
find_package(spdlog REQUIRED)
target_link_libraries(hoop_daemon PUBLIC hoop_core hoop_io hoop_config hoop_rt hoop_control
                                         hoop_service PRIVATE spdlog::spdlog)

add_executable(hoopd main.cpp)
target_link_libraries(hoopd PRIVATE hoop_daemon CLI11::CLI11)
target_compile_definitions(hoopd PRIVATE HOOP_VERSION="${PROJECT_VERSION}")
install(TARGETS hoopd DESTINATION ${CMAKE_INSTALL_BINDIR})
