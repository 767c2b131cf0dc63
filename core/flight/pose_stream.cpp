// The external-pose stream's rule (core/flight/pose_stream.hpp).

#include "core/flight/pose_stream.hpp"

#include <cmath>

#include "core/util/check.hpp"

namespace hoop::flight {

PoseStream::PoseStream(const PoseStreamSettings& settings)
    : enabled_(settings.enabled),
      period_(settings.rate_hz > 0.0 ? 1.0 / settings.rate_hz : 0.0),
      max_age_(settings.max_age) {
  HOOP_CHECK(settings.rate_hz == 0.0 || settings.rate_hz >= kMinRateHz,
             "pose rate_hz = " << settings.rate_hz);
  HOOP_CHECK(settings.max_age > 0.0, "pose max_age = " << settings.max_age);
}

void PoseStream::on_frame(double capture_time, const BodyPose& quad) {
  if (!quad.valid) {
    waiting_ = false;
    return;
  }
  if (waiting_ || sent_ > 0) {
    // A frame no newer than the last one taken is a repeat, not a measurement.
    if (capture_time <= capture_time_) return;
  }
  waiting_ = true;
  capture_time_ = capture_time;
  pose_.position = quad.position;
  pose_.attitude = quad.attitude;
  pose_.has_attitude = true;
}

std::optional<firmware::ExternalPose> PoseStream::due(double now) {
  if (!enabled_ || !waiting_) return std::nullopt;
  if (now - capture_time_ > max_age_) {
    waiting_ = false;
    ++stale_;
    return std::nullopt;
  }
  if (period_ > 0.0) {
    if (now < next_) return std::nullopt;
    // Keep to the grid, but a stream that paused (no frames) starts a new one: no burst.
    next_ = next_ + period_ > now ? next_ + period_ : now + period_;
  }
  waiting_ = false;
  ++sent_;
  return pose_;
}

}  // namespace hoop::flight
