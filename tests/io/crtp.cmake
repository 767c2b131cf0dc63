# hoop_crtp's tests: codec golden bytes and malformed inputs, the Crazyflie emulator, and the
# CRTP link against the emulator through in-memory pipes. Included from tests/io/CMakeLists.txt.
hoop_test(hoop_crtp_tests
  emulation/crazyflie_emulator_test.cpp
  emulation/emulated_release_test.cpp
  link/crtp_link_release_test.cpp
  link/crtp_link_test.cpp
  wire/crtp_commander_test.cpp
  wire/legacy_setpoint_test.cpp
  wire/crtp_downlink_test.cpp
  wire/crtp_link_bits_test.cpp
  wire/crtp_localization_test.cpp
  wire/crtp_log_test.cpp
  wire/crtp_param_test.cpp
  wire/crtp_platform_test.cpp
  wire/crtp_supervisor_test.cpp
)
target_link_libraries(hoop_crtp_tests PRIVATE hoop_crtp)

# Replaces the global operator new (tests/counting_allocator.cpp): its own executable.
hoop_test(hoop_crtp_allocation_tests
  ../counting_allocator.cpp
  link/crtp_link_allocation_test.cpp
)
target_link_libraries(hoop_crtp_allocation_tests PRIVATE hoop_crtp)
