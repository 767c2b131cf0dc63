# CRTP over CAN framing (golden frames, every loss pattern), the UDP pipe against its server on
# loopback, the CAN pipe over a socketpair and open_can_pipe on this machine's kernel.
hoop_test(hoop_can_udp_tests
  wire/crtp_can_test.cpp
  link/udp_pipe_test.cpp
  link/can_pipe_test.cpp
)
target_link_libraries(hoop_can_udp_tests PRIVATE hoop_can_udp)
