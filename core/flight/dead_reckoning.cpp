#include "core/flight/dead_reckoning.hpp"

#include <algorithm>
#include <cmath>

#include "core/math/euler_zyx.hpp"
#include "core/util/check.hpp"

namespace hoop::flight {

DeadReckoning::DeadReckoning(double mass, double gravity, const Eigen::Vector3d& drag)
    : mass_(mass), gravity_(gravity), drag_(drag) {
  HOOP_CHECK(std::isfinite(mass) && mass > 0.0 && std::isfinite(gravity) && gravity > 0.0 &&
                 drag.allFinite() && (drag.array() >= 0.0).all(),
             "mass " << mass << ", gravity " << gravity << ", drag " << drag.transpose());
}

void DeadReckoning::reset(const model::State& x) {
  if (!x.segment<3>(model::kPos).allFinite() || !x.segment<3>(model::kVel).allFinite() ||
      !x.segment<3>(model::kEuler).allFinite() || !x.segment<2>(model::kEulerRate).allFinite()) {
    return;
  }
  position_ = x.segment<3>(model::kPos);
  velocity_ = x.segment<3>(model::kVel);
  euler_ = x.segment<3>(model::kEuler);
  tilt_rate_ = x.segment<2>(model::kEulerRate);
}

void DeadReckoning::advance(const control::AttitudeCommand& c, double dt, double hover) {
  if (!(dt > 0.0) || !std::isfinite(dt) || !(hover > 0.0) || !std::isfinite(hover)) return;
  if (!std::isfinite(c.thrust) || !std::isfinite(c.roll) || !std::isfinite(c.pitch) ||
      !std::isfinite(c.yaw_rate)) {
    return;
  }
  dt = std::min(dt, kLongestStep);
  const double lift = gravity_ * c.thrust / hover;  // m/s² along the thrust axis
  const Eigen::Vector2d target(c.roll, c.pitch);
  const int steps = static_cast<int>(std::ceil(dt / kStep));
  const double h = dt / steps;
  for (int i = 0; i < steps; ++i) {
    // Semi-implicit Euler: the rate first, the angle from the new rate.
    tilt_rate_ += h * (kStiffness * (target - euler_.head<2>()) - kDamping * tilt_rate_);
    euler_.head<2>() += h * tilt_rate_;
    euler_[2] += h * c.yaw_rate;
    const Eigen::Vector3d axis = math::thrust_axis(euler_).axis;
    const Eigen::Vector3d a =
        axis * lift - drag_.cwiseProduct(velocity_) / mass_ - Eigen::Vector3d(0.0, 0.0, gravity_);
    velocity_ += h * a;
    position_ += h * velocity_;
  }
}

}  // namespace hoop::flight
