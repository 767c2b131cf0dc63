#pragma once
// Which mocap poses of the quad go to the vehicle as external poses (the onboard Kalman
// filter's measurement; docs/protocols/crtp.md "External pose"), one rule for the real-time
// daemon's radio thread and for the virtual-time trials:
//   - only a pose mocap measured: each valid quad pose at most once, never one extrapolated
//     or repeated, so that a lost body (or lost mocap) stops the stream at once and the
//     estimator coasts on its own model instead of being fed a stale position;
//   - only a fresh one: a pose whose capture is older than `max_age` when it could go out is
//     dropped (a frame held up in a queue is worse than none);
//   - at most `rate_hz` on average (0: every frame). The send times keep to a grid of
//     1/rate_hz, so a 100 Hz stream from 120 Hz mocap sends 100 poses a second, not the
//     60 that "at least 1/rate_hz apart" would; it never sends faster than frames come.
// Pure arithmetic on the times it is given; no allocation.

#include <cstdint>
#include <optional>

#include "core/firmware/external_pose.hpp"
#include "core/flight/mocap_frame.hpp"

namespace hoop::flight {

// config::pose_stream_settings() (config/runtime_settings.hpp) fills them from the config.
// Unset, the rate and the age are NaN (refused) and the stream off.
struct PoseStreamSettings {
  double rate_hz = NAN;  // 0: every frame; else at least kMinRateHz (transports.pose_rate_hz)
  double max_age = NAN;  // s from capture to send (transports.pose_max_age)
  bool enabled = false;  // false: nothing is ever due (transports.stream_pose)
};

class PoseStream {
 public:
  static constexpr double kMinRateHz = firmware::kMinPoseRateHz;

  explicit PoseStream(const PoseStreamSettings& settings);

  // Each mocap frame as it arrives (the newest replaces one not yet sent); a frame without a
  // valid quad pose withdraws the one waiting.
  void on_frame(double capture_time, const BodyPose& quad);
  void on_frame(const MocapFrame& frame) { on_frame(frame.capture_time, frame.quad); }
  // At `now`: the pose to send, if one is due (it is then taken).
  std::optional<firmware::ExternalPose> due(double now);

  std::uint64_t sent() const { return sent_; }
  std::uint64_t dropped_stale() const { return stale_; }

 private:
  bool enabled_;
  double period_;  // 0: every frame
  double max_age_;
  bool waiting_ = false;
  double capture_time_ = 0.0;
  firmware::ExternalPose pose_;
  double next_ = -1.0;  // the grid point the next send may go out at (rate-limited)
  std::uint64_t sent_ = 0, stale_ = 0;
};

}  // namespace hoop::flight
