#pragma once
// Where the thrown hoop will be (paper Eq. 3): a projectile from its observed position and
// velocity, re-anchored at every replan, with the horizontal velocity scaled by a configured
// factor, and t_wp the time its centre comes down through the passage height. The hoop's
// measured orientation gives the normal to fly through (the paper assumed throws in one plane).

#include <Eigen/Core>
#include <optional>

#include "core/slq/waypoint.hpp"

namespace hoop::estimation {

struct HoopObservation {
  double t = 0.0;                                      // s
  Eigen::Vector3d position = Eigen::Vector3d::Zero();  // hoop centre, world (Z-up)
  Eigen::Vector3d velocity = Eigen::Vector3d::Zero();  // from the observer
  Eigen::Vector3d normal =
      Eigen::Vector3d::UnitX();  // plane normal (either sign); need not be unit
};

// Every number is required (NaN until set: flight::predictor_settings() maps the config's),
// so that no default competes with the schema's; only the two below that are the caller's
// model, not the config's, have one.
struct HoopPredictorSettings {
  double gravity = NAN;                     // m/s²: vehicle.gravity
  double horizontal_velocity_factor = NAN;  // planner.horizontal_velocity_factor
  double passage_height = NAN;              // m: trial.passage_height
  // m/s along the normal at the crossing: the least one, which the replanner raises to follow
  // the dash (core/flight/pass_speed.hpp).
  double pass_speed = NAN;
  // Fraction of the hoop's in-plane velocity to match (waypoint.hpp): planner.hoop_velocity_match.
  double velocity_match = NAN;
  // The velocity observer's lag τ = 1/(2π f_c) (s). A first-order low-pass follows a body in
  // free fall τ late, so its vertical speed reads g τ high (0.16 m/s at 10 Hz, which moves the
  // predicted crossing by tens of milliseconds); the hoop's acceleration is known, so the
  // predictor takes the lag back out.
  double velocity_lag = 0.0;
  // The direction the quad travels (start to goal); the normal is flipped to agree with it,
  // and used itself when the measured normal is unusable (nearly vertical or zero).
  Eigen::Vector3d travel_direction{1, 0, 0};
};

class HoopPredictor {
 public:
  // Throws std::invalid_argument for non-finite settings or a vertical travel direction.
  explicit HoopPredictor(const HoopPredictorSettings& settings);

  // The predicted waypoint, or nothing when the hoop will not come down through the passage
  // height after `observation.t` (it is below it and falling, or never rises to it).
  std::optional<slq::ProjectileWaypoint::Params> predict(const HoopObservation& observation) const;

  // The later time at which a projectile at height z with vertical speed vz, seen at t,
  // passes `height` (its descending crossing), if it does after t.
  static std::optional<double> descending_crossing(double t, double z, double vz, double height,
                                                   double gravity);

  const HoopPredictorSettings& settings() const { return settings_; }

 private:
  HoopPredictorSettings settings_;
  Eigen::Vector3d travel_;  // horizontal unit travel direction
};

}  // namespace hoop::estimation
