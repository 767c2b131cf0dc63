#pragma once
// One connection as the control server keeps it; shared by the loop (control_server.cpp) and
// the per-connection traffic (server_session.cpp), and by nothing else.

#include <chrono>
#include <cstdio>
#include <string>

#include "daemon/control/control_server.hpp"
#include "daemon/control/line_framer.hpp"

namespace hoop::control_socket {

namespace server_detail {

using Clock = std::chrono::steady_clock;

inline std::string seconds_text(double s) {
  char text[32];
  std::snprintf(text, sizeof text, "%g s", s);
  return text;
}

inline std::string describe(const PeerCredentials& peer) {
  return "pid " + std::to_string(peer.pid) + " uid " + std::to_string(peer.uid) + " gid " +
         std::to_string(peer.gid);
}

}  // namespace server_detail

struct ControlServer::Client {
  Client(int socket_fd, PeerCredentials credentials, std::size_t max_line,
         server_detail::Clock::time_point now)
      : fd(socket_fd),
        peer(credentials),
        name(server_detail::describe(credentials)),
        framer(max_line),
        last_input(now),
        last_output(now) {}

  int fd;
  PeerCredentials peer;
  std::string name;
  LineFramer framer;
  std::string unread;  // received, not yet framed: held back while the replies back up
  std::string out;     // replies not yet taken by the socket
  server_detail::Clock::time_point last_input;
  server_detail::Clock::time_point last_output;  // when the socket last took some of `out`
  bool closing = false;                          // the peer has finished sending: flush, then close
  bool dead = false;
  bool emergency = false;  // in an emergency slot: one request, kill or land
  int bad_requests = 0;
};

}  // namespace hoop::control_socket
