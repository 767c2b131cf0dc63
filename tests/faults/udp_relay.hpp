#pragma once
// A UDP relay on loopback between hoopd and `hoopsim serve`, with faults injected on the way:
// hoopd is pointed at the relay's port, the relay forwards to the real one and sends the
// replies back to whoever last wrote to it (one client, as NatNet unicast and CRTP over UDP
// have). Each direction has its own faults, changed at any time by the test while the relay's
// thread runs; NatNet frames can be rewritten (a glitch, a lost body) through the project's
// own codec. Test code: a mutex guards the faults, and nothing here is real time.

#include <netinet/in.h>

#include <atomic>
#include <cstdint>
#include <functional>
#include <mutex>
#include <random>
#include <thread>
#include <vector>

namespace hoop::testing {

// What happens to the datagrams going one way.
struct Faults;
Faults cut();
struct Faults {
  double loss = 0.0;       // each datagram dropped with this probability
  bool cut = false;        // every datagram dropped
  double delay_s = 0.0;    // each held this long
  bool duplicate = false;  // each sent twice
  bool reorder = false;    // each pair sent in the opposite order
  // Applied to each datagram that passes (false: drop it). NatNet helpers: natnet_rewrite.hpp.
  std::function<bool(std::vector<std::uint8_t>&)> rewrite;
};

// The faults the campaign uses, one each.
inline Faults cut() {
  Faults f;
  f.cut = true;
  return f;
}
inline Faults lossy(double p) {
  Faults f;
  f.loss = p;
  return f;
}
inline Faults delayed(double seconds) {
  Faults f;
  f.delay_s = seconds;
  return f;
}
inline Faults duplicated() {
  Faults f;
  f.duplicate = true;
  return f;
}
inline Faults reordered() {
  Faults f;
  f.reorder = true;
  return f;
}
inline Faults rewritten(std::function<bool(std::vector<std::uint8_t>&)> rewrite) {
  Faults f;
  f.rewrite = std::move(rewrite);
  return f;
}

struct RelayCounts {
  std::uint64_t passed = 0, dropped = 0;
};

class UdpRelay {
 public:
  enum Direction { kUp = 0, kDown = 1 };  // up: client (hoopd) to server; down: back

  // Listens on 127.0.0.1:`listen_port` (0: a free port, see port()), forwards to
  // 127.0.0.1:`server_port`. Throws when the port cannot be bound.
  UdpRelay(int listen_port, int server_port, std::uint64_t seed = 1);
  ~UdpRelay();
  UdpRelay(const UdpRelay&) = delete;
  UdpRelay& operator=(const UdpRelay&) = delete;

  void set(Direction d, Faults f);
  void set_both(const Faults& f) {
    set(kUp, f);
    set(kDown, f);
  }
  void clear() { set_both({}); }
  RelayCounts counts(Direction d) const;
  int port() const { return port_; }  // where hoopd is to send

 private:
  struct Held {
    std::int64_t due_ns;
    Direction direction;
    std::vector<std::uint8_t> bytes;
  };
  void run();
  void pass(Direction d, std::vector<std::uint8_t> bytes, std::int64_t now_ns);
  void send(Direction d, const std::vector<std::uint8_t>& bytes);

  int port_ = 0;
  int front_ = -1;  // hoopd's side
  int back_ = -1;   // connected to the server
  sockaddr_in client_{};
  bool have_client_ = false;
  std::atomic<bool> stop_{false};
  mutable std::mutex mutex_;
  Faults faults_[2];
  RelayCounts counts_[2];
  std::vector<Held> held_;
  std::vector<std::uint8_t> reorder_slot_[2];
  bool slot_full_[2] = {false, false};
  std::mt19937_64 rng_;
  std::thread thread_;
};

}  // namespace hoop::testing
