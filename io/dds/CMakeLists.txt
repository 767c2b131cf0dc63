# hoop_dds: Cyclone DDS (C API) for ROS 2-compatible mocap in and telemetry out.
#   hoop_dds_msgs  the C code idlc generates from idl/ (the ROS 2 messages hoopd uses, and its own)
#   hoop_dds       participant, pose source and telemetry publisher (C++ over the C API)
# Debian 12 ships Cyclone 0.10.2 without its C++ binding, so the C API it is.
enable_language(C)
find_package(CycloneDDS 0.10 REQUIRED)

# In 0.10.2 idlc_generate() makes an INTERFACE library whose sources every consumer would
# compile again; take its generated .c files into one static library instead. The IDL files
# include each other ("std_msgs.idl"), hence INCLUDES; every file is regenerated when any
# changes (idlc_generate's dependencies are all the FILES).
# hoopd/msg/State is not among them: the build writes it from the status description
# (io/status/state_idl.hpp) into hoopd_state.idl, here in the build tree.
set(hoop_state_idl_file ${CMAKE_CURRENT_BINARY_DIR}/generated/hoopd_state.idl)
add_custom_command(
  OUTPUT ${hoop_state_idl_file}
  COMMAND ${CMAKE_COMMAND} -E make_directory ${CMAKE_CURRENT_BINARY_DIR}/generated
  COMMAND hoop_state_idl ${hoop_state_idl_file}
  DEPENDS hoop_state_idl
  COMMENT "Writing hoopd/msg/State's IDL from the status description")
set(hoop_dds_idl
  idl/builtin_interfaces.idl
  idl/std_msgs.idl
  idl/geometry_msgs.idl
  idl/nav_msgs.idl
  idl/motion_capture_tracking_interfaces.idl
  idl/hoopd_msgs.idl
  ${hoop_state_idl_file}
)
idlc_generate(TARGET hoop_dds_idl FILES ${hoop_dds_idl}
              INCLUDES ${CMAKE_CURRENT_SOURCE_DIR}/idl
              WARNINGS no-implicit-extensibility)
get_target_property(hoop_dds_idl_outputs hoop_dds_idl INTERFACE_SOURCES)
list(FILTER hoop_dds_idl_outputs INCLUDE REGEX "\\.c$")
add_library(hoop_dds_msgs STATIC ${hoop_dds_idl_outputs})
# Generated C: none of the project's (C++) warning flags; C++ users include the headers
# through io/dds/dds_msgs.hpp, which silences what they would warn about.
target_include_directories(hoop_dds_msgs PUBLIC ${CMAKE_CURRENT_BINARY_DIR})
target_link_libraries(hoop_dds_msgs PUBLIC CycloneDDS::ddsc)

add_library(hoop_dds STATIC
  dds_participant.cpp
  dds_pose_source.cpp
  dds_entities.cpp
  ros_conversions.cpp
  telemetry_publisher.cpp
)
target_link_libraries(hoop_dds PUBLIC hoop_core hoop_dds_msgs CycloneDDS::ddsc Threads::Threads)
