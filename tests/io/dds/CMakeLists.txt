# hoop_dds_tests: the DDS topics as ROS 2 peers see them, over Cyclone on loopback only
# (loopback.xml: unicast discovery, no multicast). Each test process picks its own domain from
# its pid (dds_test_support.cpp), so parallel ctest runs do not meet.
hoop_test(hoop_dds_tests
  dds_pose_source_test.cpp
  dds_test_support.cpp
  ros_conversions_test.cpp
  state_idl_test.cpp
  telemetry_publisher_test.cpp
)
target_link_libraries(hoop_dds_tests PRIVATE hoop_dds hoop_status)
# The State IDL the build wrote (io/dds/CMakeLists.txt), to compare with the description's.
target_compile_definitions(hoop_dds_tests PRIVATE
                           HOOP_STATE_IDL="${PROJECT_BINARY_DIR}/io/dds/generated/hoopd_state.idl")

# motion_capture_tracking's stand-in in a separate process (dds_pose_source_test.cpp).
add_executable(hoop_dds_mocap_publisher mocap_publisher_main.cpp)
target_link_libraries(hoop_dds_mocap_publisher PRIVATE hoop_dds)
target_compile_definitions(hoop_dds_tests PRIVATE
                           HOOP_DDS_MOCAP_PUBLISHER="$<TARGET_FILE:hoop_dds_mocap_publisher>")
add_dependencies(hoop_dds_tests hoop_dds_mocap_publisher)

# Label the discovered tests `dds` and give them CYCLONEDDS_URI. hoop_test() has already called
# gtest_discover_tests, whose file (run by ctest) sets hoop_dds_tests_TESTS to the tests it
# found; this file is included after it. (The tests also set CYCLONEDDS_URI themselves before
# their first participant, so that running the binary by hand is the same test.)
set(hoop_dds_properties ${CMAKE_CURRENT_BINARY_DIR}/hoop_dds_tests_properties.cmake)
file(WRITE ${hoop_dds_properties}
     "if(hoop_dds_tests_TESTS)\n"
     "  set_tests_properties(\${hoop_dds_tests_TESTS} PROPERTIES LABELS dds ENVIRONMENT\n"
     "    \"CYCLONEDDS_URI=file://${CMAKE_CURRENT_SOURCE_DIR}/loopback.xml\")\n"
     "endif()\n")
set_property(DIRECTORY APPEND PROPERTY TEST_INCLUDE_FILES ${hoop_dds_properties})
