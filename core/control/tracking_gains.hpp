#pragma once
// Gains of the 100 Hz position loop (paper §IV-C), filled from the config's `tracking` section.

namespace hoop::control {

struct AltitudeGains {
  double kp = 0.4;        // N/m
  double ki = 0.1;        // N/(m s)
  double kd = 0.2;        // N s/m
  double i_limit = 0.05;  // N
  bool operator==(const AltitudeGains&) const = default;
};

struct LateralGains {
  double kp = 0.35;  // rad/m
  double kd = 0.2;   // rad s/m
  bool operator==(const LateralGains&) const = default;
};

struct TrackingGains {
  AltitudeGains altitude;
  LateralGains lateral;
  double yaw_kp = 2.0;  // 1/s: yaw-rate command per rad of yaw error
  // Look-ahead into the trajectory (the paper's index bias), separately for the position and
  // velocity the feedback tracks and for the feed-forward attitude and thrust, which the
  // onboard attitude loop takes time to realize.
  double lookahead = 0.0;               // s
  double feedforward_lookahead = 0.03;  // s
  // Roll and pitch command limit. Beyond 44.4° the 0.4395 N of linear_0.120 no longer holds
  // the hover, and the loop's height-first rule (position_controller.cpp) takes the tilt back
  // whenever height is wanted: the rest is for a plan that dives (docs/configuration.md
  // "Thrust and tilt limits": 52° against 44° took far_start.yaml from 77.5 to 93.5 % clean,
  // 56° with the floor guard's 0.65 and 0.3 s against 52° from 94.3 to 95.4 % and descent.yaml
  // from 97.5 to 98.5 %, 1000 trials).
  double max_tilt_deg = 56.0;
  bool operator==(const TrackingGains&) const = default;
};

}  // namespace hoop::control
