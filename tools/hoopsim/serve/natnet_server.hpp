#pragma once
// `hoopsim serve`'s NatNet side: Motive's command port as natnet:// clients expect it
// (io/mocap/natnet_source.hpp). CONNECT is answered with SERVERINFO (NatNet 4.1, "hoopsim")
// and makes the sender a client; REQUEST_MODELDEF is answered with the two rigid bodies;
// KEEPALIVE keeps a client; DISCONNECT or 10 s of silence ends it. Frames go to every client
// (unicast) or to the group's data port (multicast: serve_endpoints.hpp). One thread; every
// call is non-blocking.

#include <netinet/in.h>

#include <cstdint>
#include <functional>
#include <memory>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "core/util/result.hpp"
#include "tools/hoopsim/serve/natnet_clients.hpp"
#include "tools/hoopsim/serve/natnet_frames.hpp"
#include "tools/hoopsim/serve/serve_endpoints.hpp"

namespace hoop::tools {

struct NatnetServerStats {
  std::uint64_t requests = 0;
  std::uint64_t malformed = 0;  // too short, or a header that disagrees with the datagram
  std::uint64_t ignored = 0;    // messages it does not answer
  std::uint64_t frames_sent = 0;
  std::uint64_t send_failures = 0;
};

class NatnetServer {
 public:
  using Log = std::function<void(const std::string&)>;

  // Binds the command socket; an error names the address and the errno text (a port in use).
  static Result<std::unique_ptr<NatnetServer>> open(const NatnetListen& listen,
                                                    const ServedBodies& bodies, Log log);
  ~NatnetServer();
  NatnetServer(const NatnetServer&) = delete;
  NatnetServer& operator=(const NatnetServer&) = delete;

  // Answers every request waiting, and forgets silent clients, at world time t.
  void service(double t);
  // One FRAMEOFDATA datagram to the clients (or the group).
  void send_frame(std::span<const std::uint8_t> datagram);

  std::uint16_t port() const { return port_; }
  std::size_t clients() const { return clients_.size(); }
  const NatnetServerStats& stats() const { return stats_; }

 private:
  NatnetServer(int fd, const NatnetListen& listen, const ServedBodies& bodies, Log log);
  void answer(std::span<const std::uint8_t> datagram, const sockaddr_in& from, double t);
  void send_to(const sockaddr_in& to, std::span<const std::uint8_t> bytes);

  int fd_;
  NatnetListen listen_;
  std::uint16_t port_ = 0;
  sockaddr_in group_{};
  NatnetClients clients_;
  Log log_;
  std::vector<std::uint8_t> buffer_;    // one received datagram
  std::vector<std::uint8_t> modeldef_;  // the MODELDEF, encoded once
  double next_expiry_ = 0.0;
  NatnetServerStats stats_;
};

}  // namespace hoop::tools
