# The control socket: protocol, credentials, framing and the server with real clients; and
# hoopctl, as a library (rendering, exit statuses) and as the shipped binary.
add_executable(hoop_control_tests
  control_server_abuse_test.cpp
  control_server_test.cpp
  line_framer_test.cpp
  peer_test.cpp
  protocol_test.cpp
  test_support.cpp
)
target_link_libraries(hoop_control_tests PRIVATE hoop_control GTest::gtest_main Threads::Threads)
gtest_discover_tests(hoop_control_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS concurrency)

add_executable(hoopctl_tests
  ${PROJECT_SOURCE_DIR}/tests/tools/hoopctl/exit_status_test.cpp
  ${PROJECT_SOURCE_DIR}/tests/tools/hoopctl/render_test.cpp
)
target_link_libraries(hoopctl_tests PRIVATE hoop_tools_hoopctl GTest::gtest_main)
gtest_discover_tests(hoopctl_tests DISCOVERY_TIMEOUT 60 TEST_PREFIX "hoopctl.")

# The real hoopctl binary against nothing, a locked directory and a fake daemon.
add_executable(hoopctl_fake_daemon fake_daemon.cpp)
target_link_libraries(hoopctl_fake_daemon PRIVATE hoop_control)
foreach(case help usage not_running permission daemon)
  add_test(NAME hoopctl.${case}
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/hoopctl_cli_test.sh ${case}
                   $<TARGET_FILE:hoopctl> $<TARGET_FILE:hoopctl_fake_daemon>)
  set_tests_properties(hoopctl.${case} PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 60)
endforeach()
