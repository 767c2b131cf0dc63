#pragma once
// How fast a plan asks to go through the hoop. The paper asked one speed along the hoop's
// normal of every crossing. A quad far from the hoop, or one that climbs to it, then dashes
// faster than that and must brake for it just before the hoop, which takes more tilt than the
// position loop's limit (tracking.max_tilt_deg) gives: the quad came through early and fast,
// where the falling hoop was still 0.2-0.4 m higher in the traced trials (docs/performance.md
// "Combined factors"). So the speed asked is a share of the one the quad would arrive with at
// a steady acceleration from where it is to the hoop's centre at the chosen crossing time:
// the plan then keeps to the dash it can fly, braking a little, and never asks less than the
// old fixed speed. Evaluated at every replan; while the quad flies a steady acceleration to an
// unmoved crossing time it asks the same (that arrival speed is the same from any point of
// it). docs/design.md "The pass speed" has the figures.

#include <cmath>

#include "core/model/quad_model.hpp"
#include "core/slq/waypoint.hpp"

namespace hoop::flight {

// Unset (NaN) until the config's values fill it (config/planner_settings.cpp, through
// PipelineSettings): a rule left unset is refused, not flown at 0 m/s.
struct PassSpeedRule {
  double least = NAN;  // m/s: planner.pass_speed, the speed asked when the share gives less
  double share = NAN;  // of the steady arrival speed: planner.pass_speed_share (0: always least)
  double most = NAN;   // m/s: planner.pass_speed_max
};

// The speed along `hoop.normal` a plan from the quad's state x at time t should ask at the
// crossing time hoop.t_wp: share × (2 d / T − v), with d the distance along the normal from
// the quad to the hoop's centre at t_wp, T = t_wp − t and v the quad's velocity along the
// normal, within [least, most]. With no time left (T under 1 ms) or a non-finite input it is
// `least`. Throws std::invalid_argument for a rule that is not finite, a negative share or
// least, or most below least (check_settings refuses such settings before a Replanner is
// built, so a solve never throws here).
double pass_speed(const model::State& x, double t, const slq::ProjectileWaypoint::Params& hoop,
                  const PassSpeedRule& rule);

// How much of the hoop's in-plane velocity (`planner.hoop_velocity_match`, `match`) a plan from
// the quad's state x at t should ask to match at hoop.t_wp. Matching the hoop's fall makes the
// crossing point forgive a timing error, but a quad that must climb to the crossing cannot
// also arrive falling with the hoop: its plan traded the climb against the asked descent and
// crossed low. So the share falls with the climb a steady acceleration to the hoop's centre
// would arrive with, 2 Δz / T − v_z: all of `match` for a level or descending arrival, none
// from an arrival kNoMatchClimb up. climb.yaml (0.8 m climbs), 1000 trials: 94.4 → 95.9 %
// clean, 5.3 → 4.4 cm; mixed_climb.yaml 88.4 → 88.3 % and two combined draws 79.9 → 79.8 and
// 87.8 → 87.7 % (16 × 200 trials); the suite's other hard files within 0.3 % (300 trials).
// With no time left or a non-finite input it is `match`.
inline constexpr double kNoMatchClimb = 2.0;  // m/s: 1 and 1.5 gave 94.5 and 95.8 % on climb
double matched_share(const model::State& x, double t, const slq::ProjectileWaypoint::Params& hoop,
                     double match);

}  // namespace hoop::flight
