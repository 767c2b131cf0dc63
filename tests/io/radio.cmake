# The Crazyradio carrier against a fake dongle that behaves as the firmwares do (set-up
# requests, status bytes, loss, the Crazyflie's side of safelink), its protocol helpers, its
# per-packet path without allocation, and open_radio_pipe on this machine's USB.
hoop_test(hoop_radio_tests
  link/fake_crazyradio.cpp
  link/crazyradio_protocol_test.cpp
  link/crazyradio_pipe_test.cpp
  link/crazyradio_safelink_test.cpp
  link/crazyradio_open_test.cpp
  link/crazyradio_allocation_test.cpp
  ${PROJECT_SOURCE_DIR}/tests/counting_allocator.cpp
)
target_link_libraries(hoop_radio_tests PRIVATE hoop_radio)
