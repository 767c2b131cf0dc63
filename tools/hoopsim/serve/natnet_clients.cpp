// The NatNet client table of hoopsim serve (natnet_clients.hpp).

#include "tools/hoopsim/serve/natnet_clients.hpp"

#include <arpa/inet.h>

#include <algorithm>

namespace hoop::tools {

namespace {

bool same(const sockaddr_in& a, const sockaddr_in& b) {
  return a.sin_addr.s_addr == b.sin_addr.s_addr && a.sin_port == b.sin_port;
}

}  // namespace

NatnetClients::Client* NatnetClients::find(const sockaddr_in& a) {
  for (auto& c : clients_) {
    if (same(c.address, a)) return &c;
  }
  return nullptr;
}

bool NatnetClients::connect(const sockaddr_in& from, double t) {
  if (Client* c = find(from)) {
    c->last_heard = t;
    return false;
  }
  clients_.push_back({from, t});
  return true;
}

bool NatnetClients::heard(const sockaddr_in& from, double t) {
  Client* c = find(from);
  if (c == nullptr) return false;
  c->last_heard = t;
  return true;
}

bool NatnetClients::disconnect(const sockaddr_in& from) {
  const auto it = std::find_if(clients_.begin(), clients_.end(),
                               [&](const Client& c) { return same(c.address, from); });
  if (it == clients_.end()) return false;
  clients_.erase(it);
  return true;
}

std::vector<sockaddr_in> NatnetClients::expire(double t) {
  std::vector<sockaddr_in> gone;
  const auto silent = [&](const Client& c) { return t - c.last_heard > timeout_s_; };
  for (const auto& c : clients_) {
    if (silent(c)) gone.push_back(c.address);
  }
  if (!gone.empty()) std::erase_if(clients_, silent);
  return gone;
}

std::string to_text(const sockaddr_in& address) {
  char text[INET_ADDRSTRLEN] = {};
  ::inet_ntop(AF_INET, &address.sin_addr, text, sizeof text);
  return std::string(text) + ":" + std::to_string(ntohs(address.sin_port));
}

}  // namespace hoop::tools
