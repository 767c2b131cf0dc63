#include "core/control/position_controller.hpp"

#include <algorithm>
#include <cmath>

#include "core/estimation/velocity_observer.hpp"
#include "core/util/check.hpp"

namespace hoop::control {

Reference hover_reference(const Eigen::Vector3d& position, double yaw, double hover_thrust) {
  Reference r;
  r.position = position;
  r.yaw = yaw;
  r.thrust = hover_thrust;
  return r;
}

Reference reference_at(const slq::Plan& plan, double t) {
  const int n = plan.knots();
  const double s = std::clamp((t - plan.t0) / plan.dt, 0.0, static_cast<double>(n));
  const int k = std::min(static_cast<int>(s), n - 1);
  const double f = s - k;
  const auto i0 = static_cast<std::size_t>(k), i1 = i0 + 1;
  const model::State x = (1.0 - f) * plan.states[i0] + f * plan.states[i1];
  // Inputs live on the intervals: the last one holds to the end of the horizon.
  const std::size_t u1 = std::min<std::size_t>(i1, static_cast<std::size_t>(n - 1));
  const double thrust = (1.0 - f) * plan.inputs[i0][0] + f * plan.inputs[u1][0];
  Reference r;
  r.position = x.segment<3>(model::kPos);
  r.velocity = x.segment<3>(model::kVel);
  r.roll = x[model::kEuler];
  r.pitch = x[model::kEuler + 1];
  r.yaw = x[model::kEuler + 2];
  r.thrust = thrust;
  return r;
}

PositionController::PositionController(const TrackingGains& g, double thrust_limit,
                                       double thrust_floor)
    : gains_(g),
      thrust_max_(thrust_limit),
      thrust_min_(thrust_floor),
      max_tilt_(g.max_tilt_deg * M_PI / 180.0) {
  HOOP_CHECK(std::isfinite(thrust_limit) && thrust_limit > 0, "thrust_limit = " << thrust_limit);
  HOOP_CHECK(std::isfinite(thrust_floor) && thrust_floor >= 0 && thrust_floor < thrust_limit,
             "thrust_floor = " << thrust_floor << " with thrust_limit " << thrust_limit);
  HOOP_CHECK(
      g.altitude.kp >= 0 && g.altitude.ki >= 0 && g.altitude.kd >= 0 && g.altitude.i_limit >= 0,
      "altitude gains kp " << g.altitude.kp << ", ki " << g.altitude.ki << ", kd " << g.altitude.kd
                           << ", i_limit " << g.altitude.i_limit);
  HOOP_CHECK(g.lateral.kp >= 0 && g.lateral.kd >= 0 && g.yaw_kp >= 0,
             "lateral kp " << g.lateral.kp << ", kd " << g.lateral.kd << ", yaw_kp " << g.yaw_kp);
  HOOP_CHECK(g.max_tilt_deg > 0 && g.max_tilt_deg < 90, "max_tilt_deg = " << g.max_tilt_deg);
}

void PositionController::set_thrust_limit(double thrust_limit) {
  // Called on the 100 Hz path, where nothing may throw: a limit that is no limit is ignored and
  // the last good one kept (the constructor checked the first).
  if (std::isfinite(thrust_limit) && thrust_limit > 0) thrust_max_ = thrust_limit;
}

void PositionController::set_integral(double integral) {
  if (std::isfinite(integral)) {
    integral_ = std::clamp(integral, -gains_.altitude.i_limit, gains_.altitude.i_limit);
  }
}

void PositionController::set_thrust_floor(double thrust_floor) {
  if (std::isfinite(thrust_floor) && thrust_floor >= 0) thrust_min_ = thrust_floor;
}

void PositionController::set_floor_guard(double floor_height, double hover_thrust, double gravity) {
  guard_floor_ = floor_height;
  guard_hover_ = hover_thrust;
  guard_gravity_ = gravity;
}

AttitudeCommand PositionController::update(const Measurement& m, const Reference& r, double dt) {
  const Eigen::Vector3d e = r.position - m.position;
  const Eigen::Vector3d e_dot = r.velocity - m.velocity;

  // Altitude: the integral is clamped (anti-windup) and frozen when dt is not sane.
  if (std::isfinite(dt) && dt > 0.0) {
    integral_ = std::clamp(integral_ + gains_.altitude.ki * e[2] * dt, -gains_.altitude.i_limit,
                           gains_.altitude.i_limit);
  }
  const double vertical = gains_.altitude.kp * e[2] + integral_ + gains_.altitude.kd * e_dot[2];
  // The PID asks for vertical force; the thrust axis is tilted by the current attitude.
  const double tilt = std::max(std::cos(m.euler[0]) * std::cos(m.euler[1]), 0.5);

  // Lateral: the error in the yaw frame; in this model +pitch tilts thrust to +x_yaw and
  // +roll to −y_yaw (R(η) e3 at ψ = 0 is [sin θ cos φ, −sin φ, cos θ cos φ]).
  const double c = std::cos(m.euler[2]), s = std::sin(m.euler[2]);
  const double ex = c * e[0] + s * e[1], ey = -s * e[0] + c * e[1];
  const double vx = c * e_dot[0] + s * e_dot[1], vy = -s * e_dot[0] + c * e_dot[1];

  AttitudeCommand out;
  out.pitch =
      std::clamp(r.pitch + gains_.lateral.kp * ex + gains_.lateral.kd * vx, -max_tilt_, max_tilt_);
  out.roll =
      std::clamp(r.roll - (gains_.lateral.kp * ey + gains_.lateral.kd * vy), -max_tilt_, max_tilt_);
  // The vertical force the plan wanted, plus the PID's, delivered along the attitude the
  // vehicle actually has: a lagging attitude must not turn the plan's thrust into a climb.
  const double planned_vertical = r.thrust * std::cos(r.roll) * std::cos(r.pitch);
  double wanted_vertical = planned_vertical + vertical;
  // Falling faster than the floor leaves room to brake: all of the limit, upright.
  const FloorGuard guard(guard_floor_,
                         FloorGuard::braking(thrust_max_, guard_hover_, guard_gravity_));
  const bool guard_braking = guard.must_brake(m.position[2], m.velocity[2]);
  if (guard_braking) wanted_vertical = std::max(wanted_vertical, thrust_max_);
  // The tilt at which the limit still gives the vertical force wanted: beyond it the thrust
  // saturates and the height is what is lost (a climbing dash crossed the hoop low).
  const double commanded_tilt = std::acos(std::cos(out.roll) * std::cos(out.pitch));
  const double cos_allowed = std::clamp(wanted_vertical / thrust_max_, 0.0, 1.0);
  // Never below the reference's least tilt: a lateral error still gets an answer. A fall the
  // guard brakes keeps only the least of the dash's: the floor is nearer than the fence.
  const double least =
      guard_braking ? std::min(r.least_tilt, Reference::kHeightFirstTilt) : r.least_tilt;
  const double allowed_tilt =
      std::max(std::acos(cos_allowed), std::isfinite(least) ? least : Reference::kHeightFirstTilt);
  if (commanded_tilt > allowed_tilt && commanded_tilt > 0.0) {
    const double shrink = allowed_tilt / commanded_tilt;
    out.roll *= shrink;
    out.pitch *= shrink;
  }
  // The floor under a limit lowered by a learned scale is the limit itself.
  out.thrust = std::clamp(wanted_vertical / tilt, std::min(thrust_min_, thrust_max_), thrust_max_);
  out.yaw_rate = gains_.yaw_kp * estimation::angle_difference(r.yaw, m.euler[2]);
  return out;
}

}  // namespace hoop::control
