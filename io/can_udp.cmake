# hoop_can_udp: CRTP over CAN framing (wire/crtp_can) and the UDP and SocketCAN carriers of
# CRTP packets (link/udp_pipe, link/can_pipe).
add_library(hoop_can_udp STATIC
  wire/crtp_can.cpp
  link/udp_pipe.cpp
  link/can_pipe.cpp
)
target_link_libraries(hoop_can_udp PUBLIC hoop_core Threads::Threads)
