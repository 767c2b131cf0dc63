#include "core/flight/blind_descent.hpp"

#include <algorithm>
#include <cmath>

#include "core/math/euler_zyx.hpp"

namespace hoop::flight {

double blind_fraction(const BlindDescentProfile& p, double since, double climb_brake, double push,
                      double descent_brake) {
  if (push < 0.0) push = p.push_time;
  if (since < climb_brake) return p.brake_fraction;
  since -= climb_brake;
  if (since < descent_brake) return p.descent_brake_fraction;
  since -= descent_brake;
  if (since < push) return p.push_fraction;
  return std::max(p.hold_floor, p.hold_fraction - p.hold_ramp * (since - push));
}

double blind_touchdown_time(const BlindDescentProfile& p, double height, double g,
                            double drag_per_mass, double estimate_high, double v_up,
                            double climb_brake, double push, double descent_brake) {
  // Integrated rather than solved: the ramp, the floor and the drag make a closed form longer
  // than the loop. 1 ms steps; at most a minute (a profile that never descends).
  constexpr double dt = 1e-3;
  constexpr double kMaxS = 60.0;
  const double over = 1.0 + estimate_high;
  double drop = 0.0, v = -v_up, t = 0.0;  // v: downwards
  const double h = std::max(0.0, height);
  while (drop < h && t < kMaxS) {
    const double a = g * (1.0 - blind_fraction(p, t, climb_brake, push, descent_brake) * over) -
                     drag_per_mass * v;
    v += a * dt;
    drop += v * dt;
    t += dt;
  }
  return t;
}

BlindPlan plan_blind_descent(const BlindDescentProfile& p, const BlindStart& s) {
  BlindPlan plan;
  plan.hover = std::clamp(s.used_hover, s.nominal_hover * (1.0 - p.hover_band),
                          s.nominal_hover * (1.0 + p.hover_band));
  const double v_up = s.velocity.z();
  if (v_up > p.brake_from) plan.climb_brake = v_up / (s.g * (1.0 - p.brake_fraction));
  // The push only starts a descent: one already under way needs the rest of it, or none (a
  // loss in a trial's descending pass touched down at 1.9 m/s with the whole push on top).
  const double pushed_speed = s.g * (1.0 - p.push_fraction) * p.push_time;
  double v_after = v_up;  // m/s up, once braked
  if (-v_up > p.descent_brake_from && p.descent_brake_fraction > 1.0) {
    plan.descent_brake = (-v_up - pushed_speed) / (s.g * (p.descent_brake_fraction - 1.0));
    v_after = -pushed_speed;
  }
  plan.push = p.push_time * std::clamp(1.0 + v_after / pushed_speed, 0.0, 1.0);
  // The horizontal acceleration of the last tilt at level flight, g tan(tilt) along the
  // thrust's horizontal direction, carried for the time levelling takes.
  const Eigen::Vector3d axis = math::thrust_axis(Eigen::Vector3d(s.roll, s.pitch, s.yaw)).axis;
  const Eigen::Vector2d a_tilt =
      axis.z() > 0.1 ? Eigen::Vector2d(s.g * axis.head<2>() / axis.z()) : Eigen::Vector2d::Zero();
  const Eigen::Vector2d vh = s.velocity.head<2>() + a_tilt * p.level_time;
  const double speed = vh.norm();
  if (speed > p.brake_from) {
    // A deceleration along −v̂ in the yaw frame: +pitch tilts the thrust to +x_yaw, +roll to
    // −y_yaw (core/control/position_controller.cpp).
    const double c = std::cos(s.yaw), sn = std::sin(s.yaw);
    const Eigen::Vector2d away = -vh / speed;
    const double ax = c * away.x() + sn * away.y();
    const double ay = -sn * away.x() + c * away.y();
    const double tilt = std::tan(p.brake_tilt);
    plan.pitch = std::atan(ax * tilt);
    plan.roll = -std::atan(ay * tilt);
    // v̇ = −a − k v stops after ln(1 + k v₀ / a) / k.
    const double a = s.g * tilt, k = s.horizontal_drag_per_mass;
    plan.tilt_time = k > 0.0 ? std::log1p(k * speed / a) / k : speed / a;
  }
  plan.stop_at = blind_touchdown_time(p, s.height, s.g, s.drag_per_mass, p.estimate_high, v_up,
                                      plan.climb_brake, plan.push, plan.descent_brake) +
                 p.margin;
  return plan;
}

BlindCommand blind_descent(const BlindDescentProfile& p, const BlindPlan& plan, double since) {
  BlindCommand c;
  if (since >= plan.stop_at) {
    c.done = true;
    return c;  // zero thrust, level
  }
  c.command.thrust =
      plan.hover * blind_fraction(p, since, plan.climb_brake, plan.push, plan.descent_brake);
  if (since < plan.tilt_time) {
    c.command.roll = plan.roll;
    c.command.pitch = plan.pitch;
    // The tilt's lost lift made good, so that braking does not also drop the vehicle.
    c.command.thrust /= std::cos(plan.roll) * std::cos(plan.pitch);
  }
  return c;
}

}  // namespace hoop::flight
