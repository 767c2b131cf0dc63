# The fault campaign (tests/faults/fault_rig.hpp): hoopd against hoopsim serve through
# fault-injecting relays, in real time. Label `faults`: tools/dev test runs it after the
# deterministic pass, two cases at a time, and collects each case's "[fault]" line into the
# table (tools/dev faults prints it; docs/failsafes.md keeps one run's).
add_executable(hoop_fault_tests
  link_faults_test.cpp
  mocap_faults_test.cpp
  natnet_rewrite.cpp
  process_faults_test.cpp
  trial_faults_test.cpp
  udp_relay.cpp
  unbuffered_output.cpp
  world_truth.cpp
)
target_link_libraries(hoop_fault_tests PRIVATE hoop_control hoop_io GTest::gtest_main)
target_compile_definitions(hoop_fault_tests PRIVATE HOOP_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                           HOOPD="$<TARGET_FILE:hoopd>" HOOPCTL="$<TARGET_FILE:hoopctl>"
                           HOOPSIM="$<TARGET_FILE:hoopsim>")
add_dependencies(hoop_fault_tests hoopd hoopctl hoopsim)
gtest_discover_tests(hoop_fault_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS faults TIMEOUT 180)

# The harness's own parts, fast and deterministic enough for the default pass: the verdicts
# on made-up truth, the relay between two local sockets, and the free ports.
add_executable(hoop_fault_harness_tests
  free_ports_test.cpp
  udp_relay.cpp
  udp_relay_test.cpp
  world_truth.cpp
  world_truth_test.cpp
)
target_link_libraries(hoop_fault_harness_tests PRIVATE GTest::gtest_main)
target_compile_definitions(hoop_fault_harness_tests PRIVATE HOOP_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_include_directories(hoop_fault_harness_tests PRIVATE ${PROJECT_SOURCE_DIR})
gtest_discover_tests(hoop_fault_harness_tests DISCOVERY_TIMEOUT 60)
