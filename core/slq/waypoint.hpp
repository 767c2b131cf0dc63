#pragma once
// The waypoint the SLQ cost pulls towards is a trajectory x_wp(t), not a point: for a thrown
// hoop, its predicted centre with the desired velocity along the hoop's normal (paper §IV-A).
// Implementations must be cheap and allocation-free; the solver samples them once per solve.

#include <Eigen/Core>
#include <cmath>

#include "core/model/quad_model.hpp"

namespace hoop::slq {

class WaypointTrajectory {
 public:
  virtual ~WaypointTrajectory() = default;
  // The desired state at absolute time t.
  virtual model::State at(double t) const = 0;
  // t_wp: the centre of the waypoint's Gaussian time window (absolute, s).
  virtual double crossing_time() const = 0;
};

// A fixed state to pass at a fixed time (the paper's static hoop, Fig. 2).
class StaticWaypoint final : public WaypointTrajectory {
 public:
  StaticWaypoint(const model::State& state, double t_wp) : state_(state), t_wp_(t_wp) {}
  model::State at(double) const override { return state_; }
  double crossing_time() const override { return t_wp_; }

 private:
  model::State state_;
  double t_wp_;
};

// A hoop in free flight (paper Eq. 3): its centre follows p(t) = p0 + v0 τ − ½ g τ² e3 with
// τ = t − t_anchor; the desired quad velocity is `pass_speed` along the hoop's unit normal plus
// `velocity_match` times the hoop's own velocity in its plane (mostly its fall). Matching it
// makes the crossing point insensitive to timing: arriving δt late then moves the quad
// through the hoop's plane (1 − velocity_match) v δt off centre instead of v δt. Attitude
// and rates are level and still (weight them as the cost sees fit).
class ProjectileWaypoint final : public WaypointTrajectory {
 public:
  struct Params {
    Eigen::Vector3d position = Eigen::Vector3d::Zero();  // hoop centre at t_anchor
    Eigen::Vector3d velocity = Eigen::Vector3d::Zero();  // hoop centre velocity at t_anchor
    double t_anchor = 0.0;
    double gravity = NAN;             // m/s² (vehicle.gravity, through the predictor; required)
    Eigen::Vector3d normal{1, 0, 0};  // direction the quad should fly through
    double pass_speed = NAN;          // m/s along the normal at the crossing (required)
    double velocity_match = 0.0;      // 0..1, fraction of the hoop's in-plane velocity
    double t_wp = 0.0;
    // When the centre comes down through the task's passage height. t_wp is the crossing the
    // plan aims at, which may be moved from it (core/flight/crossing_time.hpp); a dry run's
    // forecasts are of the passage.
    double t_passage = 0.0;
  };
  // Throws std::invalid_argument when the normal is not a unit vector or a value is not finite.
  explicit ProjectileWaypoint(const Params& params);

  model::State at(double t) const override;
  // The hoop's centre at time t on the projectile `params` describes (no checks, no throw).
  static Eigen::Vector3d centre(const Params& params, double t);
  double crossing_time() const override { return p_.t_wp; }
  double passage_time() const { return p_.t_passage; }
  const Params& params() const { return p_; }

 private:
  Params p_;
};

}  // namespace hoop::slq
