#pragma once
// The NatNet clients `hoopsim serve` streams to (unicast): each one that sent CONNECT, at the
// address and port it came from, until it sends DISCONNECT or stays silent (no CONNECT,
// KEEPALIVE or REQUEST_MODELDEF) for the timeout - a natnet:// client sends KEEPALIVE every
// 2 s, so 10 s is several missed ones. Pure bookkeeping: no sockets.

#include <netinet/in.h>

#include <cstddef>
#include <string>
#include <vector>

namespace hoop::tools {

class NatnetClients {
 public:
  static constexpr double kDefaultTimeoutS = 10.0;
  explicit NatnetClients(double timeout_s = kDefaultTimeoutS) : timeout_s_(timeout_s) {}

  // CONNECT from `from` at t: true when it is a new client.
  bool connect(const sockaddr_in& from, double t);
  // KEEPALIVE or another request: refreshes a known client; false when `from` is not one.
  bool heard(const sockaddr_in& from, double t);
  // DISCONNECT: false when `from` was not a client.
  bool disconnect(const sockaddr_in& from);
  // Forgets the clients silent for longer than the timeout at t, and returns them.
  std::vector<sockaddr_in> expire(double t);

  std::size_t size() const { return clients_.size(); }
  template <class F>
  void for_each(F&& f) const {
    for (const auto& c : clients_) f(c.address);
  }

 private:
  struct Client {
    sockaddr_in address{};
    double last_heard = 0.0;
  };
  Client* find(const sockaddr_in& a);

  double timeout_s_;
  std::vector<Client> clients_;
};

// "a.b.c.d:port".
std::string to_text(const sockaddr_in& address);

}  // namespace hoop::tools
