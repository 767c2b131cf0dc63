#pragma once
// One CRTP request that waits for its reply (a connect step, the trigger's parameter): sent
// when due, resent when no reply came within the timeout, given up after a few attempts. An
// attempt counts only when the vehicle could have got it (acknowledged, or sent while the
// link was up), so that a link that is down delays the request instead of failing it.

#include <cmath>

#include "io/wire/crtp_packet.hpp"

namespace hoop::io {

class CrtpPendingRequest {
 public:
  CrtpPendingRequest(double timeout_s, int attempts) : timeout_s_(timeout_s), max_(attempts) {}

  void start(const wire::CrtpPacket& packet) {
    packet_ = packet;
    active_ = true;
    awaiting_ = false;
    attempts_ = 0;
    sent_t_ = -INFINITY;
  }
  void finish() { active_ = false; }
  bool active() const { return active_; }
  const wire::CrtpPacket& packet() const { return packet_; }
  int attempts() const { return attempts_; }

  // Whether to send (again) now.
  bool due(double t) const {
    return active_ && attempts_ < max_ && (!awaiting_ || t - sent_t_ > timeout_s_);
  }
  // `delivered`: handed over and (on acknowledging pipes) acked: worth waiting for a reply;
  // otherwise it is resent at once. `counted`: an attempt that counts.
  void sent(double t, bool delivered, bool counted) {
    sent_t_ = t;
    awaiting_ = delivered;
    if (counted) ++attempts_;
  }
  // Every attempt made and the last one's wait over without a reply.
  bool given_up(double t) const {
    return active_ && attempts_ >= max_ && (!awaiting_ || t - sent_t_ > timeout_s_);
  }

 private:
  double timeout_s_;
  int max_;
  wire::CrtpPacket packet_;
  bool active_ = false;
  bool awaiting_ = false;
  int attempts_ = 0;
  double sent_t_ = -INFINITY;
};

}  // namespace hoop::io
