# Executables other than the daemon. `tools/dev` is the developers' set-up script and needs no
# build.
find_package(CLI11 REQUIRED)
find_package(fmt REQUIRED)
find_package(Threads REQUIRED)

add_library(hoop_tools_report STATIC hoopsim/flight_replay.cpp hoopsim/sweep.cpp
                                     hoopsim/trial_report.cpp)
target_link_libraries(hoop_tools_report PUBLIC hoop_core hoop_wire hoop_daemon PRIVATE fmt::fmt)

add_executable(hoopsim hoopsim/main.cpp)
target_link_libraries(hoopsim PRIVATE hoop_tools_report hoop_daemon CLI11::CLI11 Threads::Threads)

# hoopsim serve: the world in real time over NatNet and CRTP on UDP, and optionally its mocap
# frames on DDS (tools/hoopsim/serve/).
add_library(hoop_tools_serve STATIC
  hoopsim/serve/dds_pose_publisher.cpp
  hoopsim/serve/natnet_clients.cpp
  hoopsim/serve/natnet_frames.cpp
  hoopsim/serve/natnet_server.cpp
  hoopsim/serve/serve.cpp
  hoopsim/serve/serve_endpoints.cpp
  hoopsim/serve/serve_session.cpp
  hoopsim/serve/throw_control.cpp
  hoopsim/serve/truth_log.cpp
)
target_link_libraries(hoop_tools_serve PUBLIC hoop_core hoop_io hoop_daemon hoop_dds)
target_link_libraries(hoopsim PRIVATE hoop_tools_serve)

# The paper's figures, drawn with cairo and written as PNG or SVG (tools/hoopsim/plot/).
find_package(PkgConfig REQUIRED)
pkg_check_modules(CAIRO REQUIRED IMPORTED_TARGET cairo)
add_library(hoop_tools_plot STATIC
  hoopsim/plot/axes.cpp
  hoopsim/plot/cairo_canvas.cpp
  hoopsim/plot/crossings_figure.cpp
  hoopsim/plot/figure.cpp
  hoopsim/plot/figure_files.cpp
  hoopsim/plot/legend.cpp
  hoopsim/plot/replans_figure.cpp
  hoopsim/plot/side_view.cpp
  hoopsim/plot/sweep_figure.cpp
  hoopsim/plot/text.cpp
  hoopsim/plot/titles.cpp
)
# PUBLIC: the plotting headers speak cairo's types (a figure is a cairo recording surface).
target_link_libraries(hoop_tools_plot PUBLIC hoop_core hoop_tools_report PkgConfig::CAIRO
                      PRIVATE fmt::fmt)
target_link_libraries(hoopsim PRIVATE hoop_tools_plot)
install(TARGETS hoopsim DESTINATION ${CMAKE_INSTALL_BINDIR})

# The operator CLI for a running hoopd (the control socket).
add_subdirectory(hoopctl)
