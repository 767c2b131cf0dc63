#pragma once
// How fast a plan asks to go through the hoop. The paper asked one speed along the hoop's
// normal of every crossing. A quad far from the hoop, or one that climbs to it, then dashes
// faster than that and must brake for it just before the hoop, which takes more tilt than the
// position loop gives (56°): the quad comes through early and fast, where the falling hoop is
// still 0.2-0.4 m higher (docs/performance.md "Combined factors"). A quad near the hoop has
// the opposite problem. So the speed asked is a share of the one the quad would arrive with
// at a steady acceleration from where it is to the hoop's centre at the chosen crossing time:
// the plan then keeps to the dash it can fly, braking a little, within floor and ceiling
// speeds. Evaluated at every replan, it stays put along a plan that is being flown (a steady
// acceleration's arrival speed is the same from any point of it). docs/design.md "The pass
// speed" has the figures.

#include "core/model/quad_model.hpp"
#include "core/slq/waypoint.hpp"

namespace hoop::flight {

struct PassSpeedRule {
  double least = 0.0;  // m/s: planner.pass_speed, the speed asked when the share gives less
  double share = 0.0;  // of the steady arrival speed: planner.pass_speed_share (0: always least)
  double most = 0.0;   // m/s: planner.pass_speed_max
};

// The speed along `hoop.normal` a plan from the quad's state x at time t should ask at the
// crossing time hoop.t_wp: share × (2 d / T − v), with d the distance along the normal from
// the quad to the hoop's centre at t_wp, T = t_wp − t and v the quad's velocity along the
// normal, within [least, most]. With no time left (T under 1 ms) or a non-finite input it is
// `least`. Throws std::invalid_argument for a rule that is not finite, a negative share or
// least, or most below least.
double pass_speed(const model::State& x, double t, const slq::ProjectileWaypoint::Params& hoop,
                  const PassSpeedRule& rule);

}  // namespace hoop::flight
