#include "core/flight/pass_speed.hpp"

#include <algorithm>
#include <cmath>

#include "core/util/check.hpp"

namespace hoop::flight {

namespace {
// s: with less lead than this, 2 d / T divides by next to nothing. The commit window (50 ms)
// ends replanning well before it, so only a request at or past the crossing meets it.
constexpr double kLeastLead = 1e-3;
}  // namespace

double pass_speed(const model::State& x, double t, const slq::ProjectileWaypoint::Params& hoop,
                  const PassSpeedRule& rule) {
  HOOP_CHECK(
      std::isfinite(rule.least) && std::isfinite(rule.share) && std::isfinite(rule.most) &&
          rule.least >= 0.0 && rule.share >= 0.0 && rule.most >= rule.least,
      "pass speed least " << rule.least << ", share " << rule.share << ", most " << rule.most);
  const double lead = hoop.t_wp - t;
  if (!(lead >= kLeastLead)) return rule.least;
  const Eigen::Vector3d centre = slq::ProjectileWaypoint::centre(hoop, hoop.t_wp);
  const double distance = (centre - x.segment<3>(model::kPos)).dot(hoop.normal);
  const double speed = x.segment<3>(model::kVel).dot(hoop.normal);
  const double arrival = 2.0 * distance / lead - speed;
  if (!std::isfinite(arrival)) return rule.least;
  return std::clamp(rule.share * arrival, rule.least, rule.most);
}

double matched_share(const model::State& x, double t, const slq::ProjectileWaypoint::Params& hoop,
                     double match) {
  const double lead = hoop.t_wp - t;
  if (!(lead >= kLeastLead)) return match;
  const double rise = slq::ProjectileWaypoint::centre(hoop, hoop.t_wp)[2] - x[model::kPos + 2];
  const double arrival_up = 2.0 * rise / lead - x[model::kVel + 2];
  if (!std::isfinite(arrival_up)) return match;
  return match * std::clamp(1.0 - arrival_up / kNoMatchClimb, 0.0, 1.0);
}

}  // namespace hoop::flight
