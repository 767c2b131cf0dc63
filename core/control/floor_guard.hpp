#pragma once
// The floor under a trial's dash. A plan that dives to a hoop falling below the passage
// reaches the crossing falling at up to 3 m/s; the rotors' margin over the hover brakes about
// 3.9 m/s² (0.4395 N against 0.314 N for 32 g), so such a fall needs 1.2 m to stop, and the
// plan, which knows no floor, had already spent it (descent.yaml with 52° of tilt: 30 of 200
// trials hit the floor, all after a clean crossing). The guard is the stopping distance: once
// a fall at vz from z could no longer be braked above the floor with a share of that margin,
// after the time the vehicle takes to turn its thrust upright, the position loop brakes with
// all of it (docs/design.md "The floor guard").

#include <cmath>
#include <limits>

namespace hoop::control {

class FloorGuard {
 public:
  // Of the braking margin the decision counts on: the rest covers a fall that goes on growing
  // while the attitude comes upright, a decision taken a tick late, and a thrust scale learned
  // a little high. With 0.8, 3 of 1000 descent.yaml trials still hit the floor; with 0.7 none
  // (clean 91.3 → 90.6 %). 0.65 with the reaction time below came with the 56° tilt limit:
  // weak vehicles of scenarios/suite/mixed_*.yaml (thrust 0.85-0.95 of nominal, heavier,
  // slower motors) hit the floor less often than at 52° (30 of 3000 against 35; with 0.7 and
  // 0.25 s at 56°, 46), for 0.3 % of descent.yaml's and far_start.yaml's clean crossings at
  // 56° (98.8 → 98.5 %, 95.7 → 95.4 %; at 52° and 0.7, 0.25 s they were 97.5 and 94.3 %).
  static constexpr double kBrakeShare = 0.65;
  // s counted at the fall's speed before the braking thrust acts: the attitude loop turning a
  // 52-56° dash upright, the motors' lag (62.5 ms) and the radio. In a traced descent the tilt
  // took 0.15 s to come back from 54° to 23° and the fall grew by 0.33 m/s meanwhile; with
  // 0.2 s one trial of 40 came down to 9 cm, with 0.25 s the lowest is 18 cm. From 56° the
  // turn takes longer: 0.3 s.
  static constexpr double kReactionTime = 0.3;
  // m above the geofence's floor to stop: the quad's own radius, the overshoot of the loop
  // turning from braking back to the plan, and the ground effect's first few centimetres.
  static constexpr double kClearance = 0.3;
  // m/s: a slower fall is a touchdown, not a crash (a landing comes down at 0.4 m/s), and a
  // hover near the floor must not be sent the whole limit for its mocap noise.
  static constexpr double kSlowestFall = 0.25;

  // The height the guard stops above, over a floor at `ground` (m).
  static double floor_over(double ground) { return ground + kClearance; }
  // The vertical acceleration a thrust limit gives over the hover (m/s²).
  static double braking(double thrust_limit, double hover_thrust, double gravity) {
    return hover_thrust > 0.0 ? (thrust_limit - hover_thrust) * gravity / hover_thrust : 0.0;
  }

  FloorGuard() = default;  // off
  // `floor` is the height to stop above (m); `brake` the vertical acceleration the thrust
  // limit gives over the hover (m/s²). A non-finite floor, or no margin to brake with, is off.
  FloorGuard(double floor, double brake) : floor_(floor), brake_(brake) {}

  // The braking a quad at height z falling at vz (m, m/s) needs to stop above the floor, over
  // the share of the margin the guard counts on: 0 when it falls slower than kSlowestFall
  // (or the guard is off, or a value is not a number), infinity when the fall leaves no room
  // at all. Never throws.
  double usage(double z, double vz) const {
    if (!active() || !std::isfinite(z) || !(vz < -kSlowestFall)) return 0.0;
    const double room = z + vz * kReactionTime - floor_;
    if (!(room > 0.0)) return std::numeric_limits<double>::infinity();
    return vz * vz / (2.0 * kBrakeShare * brake_ * room);
  }
  // Whether that quad must brake now: it needs more than the share.
  bool must_brake(double z, double vz) const { return usage(z, vz) > 1.0; }
  bool active() const { return std::isfinite(floor_) && brake_ > 0.0; }

 private:
  double floor_ = NAN;
  double brake_ = 0.0;
};

}  // namespace hoop::control
