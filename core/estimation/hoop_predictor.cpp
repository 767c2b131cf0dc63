#include "core/estimation/hoop_predictor.hpp"

#include <cmath>

#include "core/util/check.hpp"

namespace hoop::estimation {

namespace {
Eigen::Vector3d horizontal(const Eigen::Vector3d& v) {
  return {v[0], v[1], 0.0};
}
}  // namespace

HoopPredictor::HoopPredictor(const HoopPredictorSettings& s) : settings_(s) {
  HOOP_CHECK(std::isfinite(s.gravity) && s.gravity > 0.0, "gravity = " << s.gravity);
  HOOP_CHECK(std::isfinite(s.horizontal_velocity_factor) && s.horizontal_velocity_factor >= 0.0,
             "horizontal_velocity_factor = " << s.horizontal_velocity_factor);
  HOOP_CHECK(std::isfinite(s.passage_height), "passage_height = " << s.passage_height);
  HOOP_CHECK(std::isfinite(s.pass_speed) && s.pass_speed >= 0.0, "pass_speed = " << s.pass_speed);
  HOOP_CHECK(s.velocity_match >= 0.0 && s.velocity_match <= 1.0,
             "velocity_match = " << s.velocity_match << " is outside [0, 1]");
  HOOP_CHECK(std::isfinite(s.velocity_lag) && s.velocity_lag >= 0.0 && s.velocity_lag < 1.0,
             "velocity_lag = " << s.velocity_lag);
  const Eigen::Vector3d travel = horizontal(s.travel_direction);
  HOOP_CHECK(travel.allFinite() && travel.norm() > 1e-6,
             "travel_direction " << s.travel_direction.transpose() << " has no horizontal part");
  travel_ = travel.normalized();
}

std::optional<double> HoopPredictor::descending_crossing(double t, double z, double vz,
                                                         double height, double gravity) {
  // z + vz τ − g τ² / 2 = height; the later root is the way down.
  const double disc = vz * vz + 2.0 * gravity * (z - height);
  if (disc < 0.0) return std::nullopt;  // the apex is below the height
  const double tau = (vz + std::sqrt(disc)) / gravity;
  if (tau < 0.0) return std::nullopt;  // that crossing is already past
  return t + tau;
}

std::optional<slq::ProjectileWaypoint::Params> HoopPredictor::predict(
    const HoopObservation& o) const {
  if (!std::isfinite(o.t) || !o.position.allFinite() || !o.velocity.allFinite()) {
    return std::nullopt;
  }
  const double vz = o.velocity[2] - settings_.gravity * settings_.velocity_lag;
  const auto t_wp =
      descending_crossing(o.t, o.position[2], vz, settings_.passage_height, settings_.gravity);
  if (!t_wp) return std::nullopt;

  slq::ProjectileWaypoint::Params p;
  p.position = o.position;
  p.velocity = o.velocity;
  p.velocity.head<2>() *= settings_.horizontal_velocity_factor;
  p.velocity[2] = vz;
  p.t_anchor = o.t;
  p.gravity = settings_.gravity;
  p.t_wp = *t_wp;
  p.t_passage = *t_wp;
  p.pass_speed = settings_.pass_speed;
  p.velocity_match = settings_.velocity_match;
  // The quad flies level through the hoop, so only the normal's horizontal part is usable; a
  // hoop lying nearly flat (or no orientation) leaves the travel direction.
  const Eigen::Vector3d n = o.normal.allFinite() ? horizontal(o.normal) : Eigen::Vector3d::Zero();
  const double length = n.norm();
  const bool usable = o.normal.allFinite() && length > 0.25 * o.normal.norm() && length > 1e-9;
  p.normal = usable ? Eigen::Vector3d(n / length) : travel_;
  if (p.normal.dot(travel_) < 0.0) p.normal = -p.normal;
  return p;
}

}  // namespace hoop::estimation
