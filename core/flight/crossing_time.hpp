#pragma once
// When to meet the hoop. The task names a passage height, the hoop's centre coming down
// through it; but a quad far from the hoop, or well below or above that height, cannot be
// there at that time. The plan for an unreachable waypoint trades its position against its
// timing and crosses tens of centimetres off the centre (climb.yaml: 19 cm low on average;
// far_start.yaml: 26 cm high). The hoop is a projectile, so its centre is known at every time
// of its fall: this unit moves the crossing, within a band of heights, to the time nearest
// the passage at which the quad can reach the centre, and keeps that choice while it stays in
// reach (a target that slid back towards the passage at every replan as the quad closed in
// was chased and missed). docs/design.md "The crossing time" gives the figures.

#include <cmath>

#include "core/model/quad_model.hpp"
#include "core/slq/waypoint.hpp"

namespace hoop::flight {

// Which crossing a plan aims at (`planner.crossing`): the passage itself, as the paper did, or
// the reachable time nearest it (CrossingTime below).
enum class CrossingRule { kPassage, kReachable };

// What the quad can do, as the position loop flies it; reach_envelope() (replanner.hpp) fills
// it from the pipeline's settings, whose defaults are the config's (none here: unset, the
// crossing time refuses it).
struct ReachEnvelope {
  double mass = 0.0;        // kg
  double gravity = NAN;     // m/s^2
  double thrust_max = 0.0;  // N: collective thrust a plan may use
  double thrust_min = 0.0;  // N: the least a trial commands
  double max_tilt = 0.0;    // rad: the loop's roll and pitch limit
  // s before a new plan moves the quad: radio, the attitude loop and the motors' lag
  // (planner.reach_delay)
  double delay = NAN;
  // The floor guard's (core/control/floor_guard.hpp): the height it stops above (NaN: none)
  // and the rotors' most, which it brakes with (N: the cap at 60000, above thrust_max).
  double floor = NAN;
  double thrust_cap = 0.0;

  // The envelope under a plan's limit `thrust_max` (N): a learned thrust scale lowers the
  // plan's limit and the rotors' cap alike, so the cap follows the limit's ratio. A limit at or
  // below the hover leaves no climb to share, and a non-finite one is none: the envelope is
  // kept as it is.
  ReachEnvelope under_limit(double limit) const {
    ReachEnvelope e = *this;
    if (std::isfinite(limit) && limit > mass * gravity && thrust_max > 0.0) {
      e.thrust_cap = thrust_cap * limit / thrust_max;
      e.thrust_max = limit;
    }
    return e;
  }
};

// The share of its margins a constant acceleration from the state x at t needs to put the
// quad on the hoop's centre at t_c, arriving at any velocity: the largest of the thrust above
// the hover over (thrust_max − hover), the tilt over max_tilt, the thrust below the hover
// over (hover − thrust_min), and the braking its arrival's fall needs above the floor over
// what the floor guard allows (with no floor, none). 1 is all of a margin; above 1, or
// infinity (no time left, a fall faster than free fall, or one already past the floor's
// room), is out of reach. It is a bound, not a plan: a real path also needs its crossing
// velocity and to turn its attitude. The braking share took descent.yaml from 94.0 to
// 96.0 % clean (200 trials; 89.3 → 92.3 % on 300 of seed 2), where the crossing had been
// aimed so low that the guard braked the quad out of it.
double reach_usage(const model::State& x, double t, const slq::ProjectileWaypoint::Params& hoop,
                   double t_c, const ReachEnvelope& envelope);

class CrossingTime {
 public:
  // A crossing needs at most this share of each margin: the bound is optimistic, and half
  // served climb.yaml, descent.yaml and far_start.yaml as well as any share tried (0.5 to 0.8
  // within 1 % clean on 200 trials each; docs/design.md "The crossing time").
  static constexpr double kUsageMax = 0.5;
  // Candidates are spaced by the shipped plan's knot (planner.step); finer would not move the
  // plan's waypoint window (ρ = 1000 /s², σ ≈ 0.03 s) by anything it can resolve.
  static constexpr double kStep = 0.01;  // s
  // How far below the lower of the start and the passage the hoop's centre may be crossed:
  // lower, the quad's fall through the hoop could not be braked above the floor in time.
  static constexpr double kBelow = 0.4;  // m

  // Crossing heights are kept within [min(start, passage) − kBelow, max(start, passage)].
  // Throws std::invalid_argument for non-finite heights, or an envelope whose thrust limits
  // do not lie either side of the hover.
  CrossingTime(const ReachEnvelope& envelope, double start_height, double passage_height);

  // The crossing time for `hoop` (searched outwards from its t_passage), from the quad's state
  // x at t.
  // `first` forgets the last trial's choice. Allocation-free; never throws.
  double choose(const model::State& x, double t, const slq::ProjectileWaypoint::Params& hoop,
                double thrust_max, bool first);

  double lowest() const { return lowest_; }
  double highest() const { return highest_; }

 private:
  bool allowed(const slq::ProjectileWaypoint::Params& hoop, double t_c) const;

  ReachEnvelope envelope_;
  double lowest_, highest_;
  double kept_ = NAN;  // the last choice, as an offset from the passage time (s)
};

}  // namespace hoop::flight
