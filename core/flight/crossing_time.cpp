#include "core/flight/crossing_time.hpp"

#include <algorithm>
#include <limits>

#include "core/control/floor_guard.hpp"
#include "core/util/check.hpp"

namespace hoop::flight {

namespace {
constexpr double kInfinity = std::numeric_limits<double>::infinity();
}  // namespace

double reach_usage(const model::State& x, double t, const slq::ProjectileWaypoint::Params& hoop,
                   double t_c, const ReachEnvelope& e) {
  const double tau = t_c - t - e.delay;
  if (!(tau > 1e-3)) return kInfinity;
  // Until the delay has passed the quad drifts on its velocity.
  const Eigen::Vector3d v = x.segment<3>(model::kVel);
  const Eigen::Vector3d q = x.segment<3>(model::kPos) + v * e.delay;
  const Eigen::Vector3d a =
      2.0 * (slq::ProjectileWaypoint::centre(hoop, t_c) - q - v * tau) / (tau * tau);
  const Eigen::Vector3d f = a + Eigen::Vector3d(0, 0, e.gravity);  // thrust per unit mass
  if (!f.allFinite() || f[2] <= 1e-6) return kInfinity;
  // Each margin as a share: the thrust above the hover, the tilt, the thrust below it.
  const double hover = e.mass * e.gravity;
  const double climb = std::max(0.0, e.mass * f.norm() - hover) / (e.thrust_max - hover);
  const double tilt = std::atan2(f.head<2>().norm(), f[2]) / e.max_tilt;
  const double fall = std::max(0.0, hover - e.mass * f[2]) / (hover - e.thrust_min);
  // And the braking the arrival's fall through the hoop needs, over what the floor guard
  // allows: at 1 the guard would brake at the crossing itself.
  const control::FloorGuard guard(e.floor,
                                  control::FloorGuard::braking(e.thrust_cap, hover, e.gravity));
  const double brake =
      guard.usage(slq::ProjectileWaypoint::centre(hoop, t_c)[2], v[2] + a[2] * tau);
  return std::max({climb, tilt, fall, brake});
}

CrossingTime::CrossingTime(const ReachEnvelope& e, double start_height, double passage_height)
    : envelope_(e),
      lowest_(std::min(start_height, passage_height) - kBelow),
      highest_(std::max(start_height, passage_height)) {
  HOOP_CHECK(std::isfinite(start_height) && std::isfinite(passage_height),
             "start height " << start_height << ", passage height " << passage_height);
  HOOP_CHECK(e.mass > 0 && e.gravity > 0 && e.thrust_min >= 0 &&
                 e.thrust_min < e.mass * e.gravity && e.thrust_max > e.mass * e.gravity &&
                 e.max_tilt > 0 && e.delay >= 0,
             "mass " << e.mass << ", gravity " << e.gravity << ", thrust_max " << e.thrust_max
                     << ", thrust_min " << e.thrust_min << ", max_tilt " << e.max_tilt << ", delay "
                     << e.delay);
}

// On the hoop's way down, within the band of heights.
bool CrossingTime::allowed(const slq::ProjectileWaypoint::Params& hoop, double t_c) const {
  const double vz = hoop.velocity[2] - hoop.gravity * (t_c - hoop.t_anchor);
  const double z = slq::ProjectileWaypoint::centre(hoop, t_c)[2];
  return vz <= 0.0 && z >= lowest_ && z <= highest_;
}

double CrossingTime::choose(const model::State& x, double t,
                            const slq::ProjectileWaypoint::Params& hoop, double thrust_max,
                            bool first) {
  const double t_p = hoop.t_passage;
  if (first) kept_ = NAN;
  const ReachEnvelope e = envelope_.under_limit(thrust_max);
  const auto keep = [&](double t_c) {
    kept_ = t_c - t_p;
    return t_c;
  };
  if (std::isfinite(kept_) && allowed(hoop, t_p + kept_) &&
      reach_usage(x, t, hoop, t_p + kept_, e) <= kUsageMax) {
    return t_p + kept_;
  }
  double best_t = t_p;
  double best_usage = reach_usage(x, t, hoop, t_p, e);
  if (best_usage <= kUsageMax) return keep(t_p);
  // Outwards from the passage, later and earlier in turn, while either side is in the band.
  for (int k = 1; k < 1000; ++k) {
    bool any = false;
    for (const double t_c : {t_p + k * kStep, t_p - k * kStep}) {
      if (!allowed(hoop, t_c)) continue;
      any = true;
      const double u = reach_usage(x, t, hoop, t_c, e);
      if (u <= kUsageMax) return keep(t_c);
      if (u < best_usage) {
        best_usage = u;
        best_t = t_c;
      }
    }
    if (!any) break;
  }
  // Nothing is in reach: the least out of reach, where the plan's compromise costs least.
  return keep(best_t);
}

}  // namespace hoop::flight
