#pragma once
// The link-quality figures of io/link/crtp_link, over a window of the last N events:
//   - AckWindow: acknowledging pipes (the Crazyradio): the acked share of the last N sends;
//   - EchoWindow: other pipes (UDP, CAN): the share of the last N link echoes that came back
//     within the timeout. An echo is a round trip, so with independent losses p_up and p_down
//     it reads (1 - p_up)(1 - p_down): what a request-reply exchange with the vehicle gets.
// Fixed size; no allocation.

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>

namespace hoop::io {

inline constexpr std::size_t kQualityWindowMax = 256;

class AckWindow {
 public:
  explicit AckWindow(std::size_t n) : n_(std::clamp<std::size_t>(n, 1, kQualityWindowMax)) {}
  void record(bool acked) {
    if (count_ == n_) {
      sum_ -= ring_[next_] ? 1 : 0;
    } else {
      ++count_;
    }
    ring_[next_] = acked;
    sum_ += acked ? 1 : 0;
    next_ = (next_ + 1) % n_;
  }
  // 0 before the first send.
  double share() const {
    return count_ == 0 ? 0.0 : static_cast<double>(sum_) / static_cast<double>(count_);
  }

 private:
  std::size_t n_;
  std::array<bool, kQualityWindowMax> ring_{};
  std::size_t next_ = 0, count_ = 0, sum_ = 0;
};

class EchoWindow {
 public:
  EchoWindow(std::size_t n, double timeout_s)
      : n_(std::clamp<std::size_t>(n, 1, kQualityWindowMax)), timeout_s_(timeout_s) {}

  // The sequence number of the echo about to be sent; records it as pending. Returns how many
  // pending echoes it pushed out of the window unanswered (lost).
  std::uint16_t send(double t, std::uint64_t& lost) {
    Slot& s = slots_[next_];
    if (s.state == State::kPending) {
      s.state = State::kLost;
      ++lost;
    }
    const std::uint16_t seq = sequence_++;
    s = Slot{seq, t, State::kPending};
    next_ = (next_ + 1) % n_;
    return seq;
  }
  // An echo came back; true when it was one of ours and still awaited.
  bool answered(std::uint16_t seq, double t) {
    for (std::size_t i = 0; i < n_; ++i) {
      Slot& s = slots_[i];
      if (s.state == State::kPending && s.seq == seq && t - s.sent_t <= timeout_s_) {
        s.state = State::kAnswered;
        return true;
      }
    }
    return false;
  }
  // Echoes older than the timeout become lost; returns how many.
  std::uint64_t expire(double t) {
    std::uint64_t lost = 0;
    for (std::size_t i = 0; i < n_; ++i) {
      Slot& s = slots_[i];
      if (s.state == State::kPending && t - s.sent_t > timeout_s_) {
        s.state = State::kLost;
        ++lost;
      }
    }
    return lost;
  }
  // Answered share of the resolved echoes in the window; 0 before any resolved.
  double share() const {
    std::size_t answered = 0, resolved = 0;
    for (std::size_t i = 0; i < n_; ++i) {
      if (slots_[i].state == State::kAnswered) ++answered;
      if (slots_[i].state != State::kEmpty && slots_[i].state != State::kPending) ++resolved;
    }
    return resolved == 0 ? 0.0 : static_cast<double>(answered) / static_cast<double>(resolved);
  }

 private:
  enum class State : std::uint8_t { kEmpty, kPending, kAnswered, kLost };
  struct Slot {
    std::uint16_t seq = 0;
    double sent_t = 0;
    State state = State::kEmpty;
  };
  std::size_t n_;
  double timeout_s_;
  std::array<Slot, kQualityWindowMax> slots_{};
  std::size_t next_ = 0;
  std::uint16_t sequence_ = 0;
};

}  // namespace hoop::io
