#pragma once
// Gains of the 100 Hz position loop (paper §IV-C). The config's `tracking` section fills them:
// its schema (config/schema.hpp) declares their defaults and what they were measured against.
// Here they are NaN until it does, and PositionController (the gains and the tilt) and
// flight::check_settings (the look-aheads) refuse them so.

#include <cmath>

namespace hoop::control {

struct AltitudeGains {
  double kp = NAN;       // N/m (tracking.altitude.kp)
  double ki = NAN;       // N/(m s) (tracking.altitude.ki)
  double kd = NAN;       // N s/m (tracking.altitude.kd)
  double i_limit = NAN;  // N (tracking.altitude.i_limit)
  bool operator==(const AltitudeGains&) const = default;
};

struct LateralGains {
  double kp = NAN;  // rad/m (tracking.lateral.kp)
  double kd = NAN;  // rad s/m (tracking.lateral.kd)
  bool operator==(const LateralGains&) const = default;
};

struct TrackingGains {
  AltitudeGains altitude;
  LateralGains lateral;
  double yaw_kp = NAN;  // 1/s: yaw-rate command per rad of yaw error (tracking.yaw_kp)
  // Look-ahead into the trajectory (the paper's index bias), separately for the position and
  // velocity the feedback tracks and for the feed-forward attitude and thrust, which the
  // onboard attitude loop takes time to realize.
  double lookahead = NAN;              // s (tracking.lookahead)
  double feedforward_lookahead = NAN;  // s (tracking.feedforward_lookahead)
  double max_tilt_deg = NAN;           // roll and pitch command limit (tracking.max_tilt_deg)
  bool operator==(const TrackingGains&) const = default;
};

}  // namespace hoop::control
