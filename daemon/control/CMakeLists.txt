# hoop_control: the control socket (protocol, peer credentials, the poll() server). The daemon
# wires a CommandHandler and a Logger to it; hoopctl uses the protocol half.
add_library(hoop_control STATIC
  control_server.cpp
  server_session.cpp
  peer.cpp
  protocol.cpp
  socket_file.cpp
)
target_link_libraries(hoop_control PUBLIC hoop_wire hoop_core)
