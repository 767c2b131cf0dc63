#pragma once
// A fake Motive for the natnet:// source tests: a UDP command socket on 127.0.0.1 (an
// ephemeral port, so tests run side by side) whose thread answers CONNECT with SERVERINFO and
// REQUEST_MODELDEF with MODELDEF, and counts every request; the test thread sends frames to
// the client's command socket, to a data port, or to a multicast group.

#include <netinet/in.h>

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <functional>
#include <mutex>
#include <span>
#include <string>
#include <thread>
#include <vector>

#include "io/wire/natnet_frame.hpp"
#include "io/wire/natnet_message.hpp"
#include "io/wire/natnet_modeldef.hpp"

namespace hoop::io::testing {

class FakeMotive {
 public:
  struct Options {
    wire::NatnetVersion version{4, 1};
    bool answer_connect = true;
    bool answer_model_requests = true;
    bool multicast = false;
    std::uint64_t clock_hz = 1'000'000;
  };

  explicit FakeMotive(Options options);
  ~FakeMotive();
  FakeMotive(const FakeMotive&) = delete;
  FakeMotive& operator=(const FakeMotive&) = delete;

  std::uint16_t command_port() const { return port_; }

  // The rigid bodies the next MODELDEF describes.
  void set_bodies(std::vector<std::pair<std::string, std::int32_t>> bodies);

  // Waits (up to `timeout`) until `done` holds; `done` is evaluated under the server's lock,
  // after each request it has answered.
  bool wait_until(const std::function<bool()>& done,
                  std::chrono::milliseconds timeout = std::chrono::milliseconds(2000));

  // To the socket CONNECT came from (the client's command socket).
  void send_to_client(std::span<const std::uint8_t> bytes);
  void send_to_port(std::uint16_t port, std::span<const std::uint8_t> bytes);
  void send_to_group(const std::string& group, std::uint16_t port,
                     std::span<const std::uint8_t> bytes);

  std::atomic<int> connects{0};
  std::atomic<int> keepalives{0};
  std::atomic<int> model_requests{0};
  std::atomic<int> disconnects{0};

 private:
  void run();
  void answer(const std::vector<std::uint8_t>& request, const sockaddr_in& from);

  Options options_;
  int fd_ = -1;
  std::uint16_t port_ = 0;
  std::atomic<bool> stop_{false};
  std::mutex mutex_;
  std::condition_variable changed_;
  sockaddr_in client_{};
  bool have_client_ = false;
  std::vector<wire::NatnetRigidBodyDescription> bodies_;
  std::thread thread_;
};

// A frame's datagram, in `version`'s layout, with these bodies.
std::vector<std::uint8_t> frame_datagram(wire::NatnetVersion version, std::int32_t number,
                                         std::span<const wire::NatnetRigidBody> bodies,
                                         std::int16_t params = 0);

// A body tracked at `position` with the identity attitude.
wire::NatnetRigidBody tracked(std::int32_t id, wire::NatnetVec3 position);

}  // namespace hoop::io::testing
