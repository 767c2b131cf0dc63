#pragma once
// A PacketPipe to a CrazyflieEmulator in memory, for the CRTP link's tests: acknowledging
// (like a Crazyradio: the downlink rides on acks) or not (like UDP: the downlink arrives
// through receive()), with injectable loss, a vehicle that goes silent, a broken carrier, and
// an uplink filter by port. Fixed-size queue and no allocation unless recording, so that the
// allocation test can use it.

#include <array>
#include <cstdint>
#include <optional>
#include <random>
#include <string_view>
#include <vector>

#include "io/emulation/crazyflie_emulator.hpp"
#include "io/link/crtp_link_options.hpp"
#include "io/link/packet_pipe.hpp"
#include "io/wire/crtp_link_bits.hpp"

namespace hoop::io::testing {

class EmulatedPipe final : public PacketPipe {
 public:
  struct Options {
    bool acknowledges = true;
    double uplink_loss = 0;    // share of uplink packets that never arrive (no ack)
    double downlink_loss = 0;  // acknowledging: share of acks lost; others: downlink packets
    std::uint32_t seed = 1;
  };

  EmulatedPipe(CrazyflieEmulator& vehicle, Options options)
      : vehicle_(&vehicle), options_(options), rng_(options.seed) {}

  double now = 0;            // the test sets the time before each service()
  bool silent = false;       // the vehicle is away: nothing in, nothing back
  std::string_view failure;  // non-empty: the carrier is broken
  int blocked_port = -1;     // the firmware ignores this port (the radio still acks)
  std::vector<wire::CrtpPacket>* record = nullptr;  // every packet handed to send()
  std::uint64_t delivered = 0;

  // A different vehicle from now on (a reboot: a fresh emulator).
  void replace_vehicle(CrazyflieEmulator& vehicle) {
    vehicle_ = &vehicle;
    head_ = tail_ = 0;
  }

  bool acknowledges() const override { return options_.acknowledges; }

  PipeSend send(const wire::CrtpPacket& packet) override {
    if (record != nullptr) record->push_back(packet);
    PipeSend r;
    if (!failure.empty()) {
      r.error = failure;
      return r;
    }
    r.sent = true;
    const bool arrives = !silent && !lose(options_.uplink_loss);
    if (arrives) deliver(packet.port() == blocked_port ? wire::idle_poll_packet() : packet);
    if (!options_.acknowledges) return r;
    if (!arrives || lose(options_.downlink_loss)) {
      r.retries = 3;  // the radio gave up after its retransmissions
      return r;
    }
    r.acked = true;
    r.reply = pop();
    return r;
  }

  std::optional<wire::CrtpPacket> receive() override {
    if (options_.acknowledges) return std::nullopt;
    if (!silent) {
      CrazyflieEmulator::Replies out;
      vehicle_->poll(now, out);
      for (const auto& p : out.packets()) push(p);
    }
    while (auto p = pop()) {
      if (silent || lose(options_.downlink_loss)) continue;
      return p;
    }
    return std::nullopt;
  }

 private:
  static constexpr std::size_t kQueue = 512;

  bool lose(double p) { return p > 0 && uniform_(rng_) < p; }
  void deliver(const wire::CrtpPacket& packet) {
    ++delivered;
    CrazyflieEmulator::Replies out;
    vehicle_->handle(packet, now, out);
    vehicle_->poll(now, out);
    for (const auto& p : out.packets()) push(p);
  }
  void push(const wire::CrtpPacket& p) {
    if (tail_ - head_ == kQueue) return;  // full: dropped, as the firmware's TX queue drops
    queue_[tail_++ % kQueue] = p;
  }
  std::optional<wire::CrtpPacket> pop() {
    if (head_ == tail_) return std::nullopt;
    return queue_[head_++ % kQueue];
  }

  CrazyflieEmulator* vehicle_;
  Options options_;
  std::mt19937 rng_;
  std::uniform_real_distribution<double> uniform_{0.0, 1.0};
  std::array<wire::CrtpPacket, kQueue> queue_{};
  std::size_t head_ = 0, tail_ = 0;
};

// The link's options for a test: a link loss of 0.25 s (the daemon's comes from
// failsafes.link_loss), the protocol's own knobs as they are.
inline CrtpLinkOptions test_link_options() {
  CrtpLinkOptions o;
  o.link_loss_s = 0.25;
  return o;
}

}  // namespace hoop::io::testing
