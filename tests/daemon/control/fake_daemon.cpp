// hoopctl_fake_daemon SOCKET: a control server with the scripted FakeHandler, for the tests
// that run the real hoopctl binary. Serves until SIGTERM or SIGINT, then removes its socket.

#include <csignal>
#include <iostream>

#include "tests/daemon/control/fake_handler.hpp"

namespace {

std::atomic<bool> g_stop{false};
hoop::control_socket::ControlServer* g_server = nullptr;

extern "C" void on_signal(int) {
  g_stop = true;
  if (g_server) g_server->wake();
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::cerr << "usage: hoopctl_fake_daemon SOCKET\n";
    return 2;
  }
  hoop::control_socket::testing::FakeHandler handler;
  hoop::control_socket::ControlServerOptions options;
  options.path = argv[1];
  options.group = "";
  options.max_clients = 8;
  auto server = hoop::control_socket::ControlServer::open(
      options, handler,
      [](hoop::control_socket::LogLevel, std::string_view line) { std::cerr << line << "\n"; });
  if (!server) {
    std::cerr << server.error().message << "\n";
    return 1;
  }
  g_server = server.value().get();
  std::signal(SIGTERM, on_signal);
  std::signal(SIGINT, on_signal);
  server.value()->run(g_stop);
  g_server = nullptr;
  return 0;
}
