# hoop_config: the YAML schema, its loader and validation, and the shipped configs.
find_package(yaml-cpp REQUIRED)

# config/sim.yaml is compiled in: it is the config used when none is given.
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/sim.yaml)
file(READ ${CMAKE_CURRENT_SOURCE_DIR}/sim.yaml HOOP_SIM_YAML)
configure_file(embedded_sim_config.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/embedded_sim_config.cpp @ONLY)
# scenarios/paper.yaml too: the world that sim:// transports fly against by default.
set(HOOP_SIM_WORLD_FILE ${PROJECT_SOURCE_DIR}/scenarios/paper.yaml)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${HOOP_SIM_WORLD_FILE})
file(READ ${HOOP_SIM_WORLD_FILE} HOOP_SIM_WORLD_YAML)
configure_file(embedded_sim_world.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/embedded_sim_world.cpp @ONLY)

add_library(hoop_config STATIC
  consistency.cpp
  loader.cpp
  planner_settings.cpp
  runtime_settings.cpp
  site.cpp
  scenario_loader.cpp
  summary.cpp
  text_util.cpp
  yaml_document.cpp
  yaml_reader.cpp
  yaml_writer.cpp
  ${CMAKE_CURRENT_BINARY_DIR}/embedded_sim_config.cpp
  ${CMAKE_CURRENT_BINARY_DIR}/embedded_sim_world.cpp
)
target_link_libraries(hoop_config PUBLIC hoop_core PRIVATE yaml-cpp fmt::fmt)
find_package(fmt REQUIRED)

# The hardware config is the installed one: /etc/hoopd/hoopd.yaml under the prefix /usr (the
# package's, where it is a conffile), <prefix>/etc/hoopd otherwise; the unit reads it from
# there (systemd/hoopd.service.in).
install(FILES hoopd.yaml DESTINATION ${CMAKE_INSTALL_FULL_SYSCONFDIR}/hoopd)
