#include "core/slq/waypoint.hpp"

#include <cmath>

#include "core/util/check.hpp"

namespace hoop::slq {

ProjectileWaypoint::ProjectileWaypoint(const Params& params) : p_(params) {
  HOOP_CHECK(
      p_.position.allFinite() && p_.velocity.allFinite(),
      "hoop position " << p_.position.transpose() << ", velocity " << p_.velocity.transpose());
  HOOP_CHECK(std::isfinite(p_.t_anchor) && std::isfinite(p_.t_wp) && std::isfinite(p_.t_passage) &&
                 std::isfinite(p_.gravity) && std::isfinite(p_.pass_speed),
             "t_anchor " << p_.t_anchor << ", t_wp " << p_.t_wp << ", t_passage " << p_.t_passage
                         << ", gravity " << p_.gravity << ", pass_speed " << p_.pass_speed);
  HOOP_CHECK(p_.velocity_match >= 0.0 && p_.velocity_match <= 1.0,
             "velocity_match = " << p_.velocity_match << " is outside [0, 1]");
  HOOP_CHECK(std::abs(p_.normal.norm() - 1.0) < 1e-9,
             "normal " << p_.normal.transpose() << " has length " << p_.normal.norm());
}

Eigen::Vector3d ProjectileWaypoint::centre(const Params& p, double t) {
  const double tau = t - p.t_anchor;
  Eigen::Vector3d c = p.position + p.velocity * tau;
  c[2] -= 0.5 * p.gravity * tau * tau;
  return c;
}

model::State ProjectileWaypoint::at(double t) const {
  const double tau = t - p_.t_anchor;
  model::State x = model::State::Zero();
  x.segment<3>(model::kPos) = centre(p_, t);
  Eigen::Vector3d hoop_velocity = p_.velocity;
  hoop_velocity[2] -= p_.gravity * tau;
  const Eigen::Vector3d in_plane = hoop_velocity - hoop_velocity.dot(p_.normal) * p_.normal;
  x.segment<3>(model::kVel) = p_.pass_speed * p_.normal + p_.velocity_match * in_plane;
  return x;
}

}  // namespace hoop::slq
