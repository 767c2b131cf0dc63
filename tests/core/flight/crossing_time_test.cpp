#include "core/flight/crossing_time.hpp"
#include "tests/shipped_settings.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <stdexcept>

#include "core/control/floor_guard.hpp"
#include "core/estimation/hoop_predictor.hpp"
#include "core/flight/replanner.hpp"
#include "tests/core/slq/slq_fixtures.hpp"

namespace hoop::flight {
namespace {

using Eigen::Vector3d;

constexpr double kG = 9.81;

// A hoop thrown straight up from 1.1 m at t = 0 to `apex`, with its passage through `passage`
// on the way down as t_wp, as the predictor gives it.
slq::ProjectileWaypoint::Params thrown(double apex, double passage) {
  slq::ProjectileWaypoint::Params p;
  p.position = {0, 0, 1.1};
  p.velocity = {0, 0, std::sqrt(2 * kG * (apex - 1.1))};
  p.t_anchor = 0.0;
  p.gravity = kG;
  p.t_wp = *estimation::HoopPredictor::descending_crossing(0.0, 1.1, p.velocity[2], passage, kG);
  p.t_passage = p.t_wp;
  return p;
}

double centre_height(const slq::ProjectileWaypoint::Params& p, double t) {
  return slq::ProjectileWaypoint::centre(p, t)[2];
}

model::State at_rest(const Vector3d& position) {
  model::State x = model::State::Zero();
  x.segment<3>(model::kPos) = position;
  return x;
}

// The schema's defaults, the shipped vehicle's: 32 g, 0.43 N planned, 0.15 N least, 56°.
const ReachEnvelope kEnvelope = reach_envelope(hoop::testing::shipped_settings());

TEST(ReachUsage, TheEnvelopeIsTheShippedVehicles) {
  EXPECT_DOUBLE_EQ(kEnvelope.mass, 0.032);
  EXPECT_DOUBLE_EQ(kEnvelope.thrust_max, 0.43);
  EXPECT_DOUBLE_EQ(kEnvelope.thrust_min, 0.15);
  EXPECT_NEAR(kEnvelope.max_tilt * 180 / M_PI, 56.0, 1e-12);
}

TEST(ReachUsage, MoreTimeNeedsLessAndNoTimeIsOutOfReach) {
  const auto hoop = thrown(2.5, 2.0);
  const model::State x = at_rest({-1, 0, 2.0});
  const double t_p = hoop.t_wp;
  // 1 m level: with 1 s to go the tilt (13.5° of 56°) is the largest share, and within half;
  // with 0.75 s (the paper's task) it is 24°, more, though still within half of 56°; 0.42 s
  // needs 60°, more than all of it.
  const double roomy = reach_usage(x, t_p - 1.0, hoop, t_p, kEnvelope);
  const double paper = reach_usage(x, t_p - 0.75, hoop, t_p, kEnvelope);
  EXPECT_LE(roomy, CrossingTime::kUsageMax);
  EXPECT_NEAR(paper, std::atan2(2.0 / std::pow(0.75 - kEnvelope.delay, 2), kG) / kEnvelope.max_tilt,
              1e-9);
  EXPECT_GT(paper, roomy);
  EXPECT_LT(paper, 1.0);
  EXPECT_GT(reach_usage(x, t_p - 0.42, hoop, t_p, kEnvelope), 1.0);
  // Within the delay nothing the plan says moves the quad.
  EXPECT_EQ(reach_usage(x, t_p - 0.5 * kEnvelope.delay, hoop, t_p, kEnvelope),
            std::numeric_limits<double>::infinity());
}

TEST(ReachUsage, AClimbIsCountedAgainstTheThrustAboveTheHover) {
  const auto hoop = thrown(2.5, 2.0);
  // Straight below the crossing point, 0.5 m down, 0.6 s to go: a = 2 × 0.5 / 0.52².
  const model::State x = at_rest({0, 0, 1.5});
  const double a = 1.0 / std::pow(0.6 - kEnvelope.delay, 2);
  const double hover = kEnvelope.mass * kG;
  EXPECT_NEAR(reach_usage(x, hoop.t_wp - 0.6, hoop, hoop.t_wp, kEnvelope),
              (kEnvelope.mass * (kG + a) - hover) / (kEnvelope.thrust_max - hover), 1e-9);
}

TEST(ReachUsage, AFallFasterThanFreeFallIsOutOfReach) {
  const auto hoop = thrown(2.5, 2.0);
  // 2 m above the hoop's centre with 0.3 s to go: that needs the thrust to pull down.
  const model::State x = at_rest({-0.2, 0, 4.0});
  EXPECT_EQ(reach_usage(x, hoop.t_wp - 0.3, hoop, hoop.t_wp, kEnvelope),
            std::numeric_limits<double>::infinity());
}

TEST(ReachUsage, TheEnvelopeKnowsTheFloorGuard) {
  // 0.3 m above the default geofence's floor; the rotors' 0.4395 N over the 0.314 N hover.
  EXPECT_DOUBLE_EQ(kEnvelope.floor, 0.0 + control::FloorGuard::kClearance);
  EXPECT_NEAR(kEnvelope.thrust_cap, 0.4395, 1e-4);
}

// A weak vehicle's learned scale k lowers the plan's limit to thrust_max / k, and the rotors'
// cap the floor guard brakes with by the same ratio; a limit that leaves no climb is ignored.
TEST(ReachEnvelope, UnderALowerLimitTheRotorsCapFollowsIt) {
  const ReachEnvelope weak = kEnvelope.under_limit(kEnvelope.thrust_max / 1.1);
  EXPECT_DOUBLE_EQ(weak.thrust_max, kEnvelope.thrust_max / 1.1);
  EXPECT_NEAR(weak.thrust_cap, kEnvelope.thrust_cap / 1.1, 1e-12);
  EXPECT_EQ(weak.floor, kEnvelope.floor);
  for (const double none :
       {0.3, static_cast<double>(NAN), std::numeric_limits<double>::infinity()}) {
    const ReachEnvelope kept = kEnvelope.under_limit(none);
    EXPECT_EQ(kept.thrust_max, kEnvelope.thrust_max) << none;
    EXPECT_EQ(kept.thrust_cap, kEnvelope.thrust_cap) << none;
  }
}

// descent.yaml's task late in a low throw: 1 m across and 0.4 m down onto a hoop that has
// fallen to 0.9 m, with 0.6 s to go. The fall the constant acceleration arrives with,
// 2 × 0.4 / 0.52 = 1.5 m/s, could not be braked in the 15 cm left above the guard's floor:
// that share is the largest, where every other margin needs less than all of itself.
TEST(ReachUsage, AFallTheFloorGuardCouldNotStopIsCountedAgainstItsBraking) {
  const auto hoop = thrown(1.9, 1.6);
  const double t_c = hoop.t_wp + 0.2;
  const Vector3d centre = slq::ProjectileWaypoint::centre(hoop, t_c);
  ASSERT_NEAR(centre[2], 0.9, 0.05);
  const double t = t_c - 0.6;
  const double tau = 0.6 - kEnvelope.delay;
  const model::State x = at_rest(centre + Vector3d(-1.0, 0, 0.4));
  const double vz = -2.0 * 0.4 / tau;
  const double room = centre[2] + vz * control::FloorGuard::kReactionTime - kEnvelope.floor;
  ASSERT_GT(room, 0.0);
  const double usage = reach_usage(x, t, hoop, t_c, kEnvelope);
  const double brake = (kEnvelope.thrust_cap - 0.032 * kG) / 0.032;
  EXPECT_NEAR(usage, vz * vz / (2 * control::FloorGuard::kBrakeShare * brake * room), 1e-9);
  EXPECT_GT(usage, 1.0);
  ReachEnvelope open = kEnvelope;  // no floor
  open.floor = NAN;
  EXPECT_LT(reach_usage(x, t, hoop, t_c, open), 1.0);
  // From 0.8 m above it the fall (3.1 m/s) has no room at all: out of reach, though the thrust
  // still points up.
  const model::State high = at_rest(centre + Vector3d(-1.0, 0, 0.8));
  EXPECT_EQ(reach_usage(high, t, hoop, t_c, kEnvelope), std::numeric_limits<double>::infinity());
  EXPECT_LT(reach_usage(high, t, hoop, t_c, open), std::numeric_limits<double>::infinity());
}

TEST(CrossingTime, AReachablePassageIsKept) {
  const auto hoop = thrown(2.5, 2.0);
  CrossingTime crossing(kEnvelope, 2.0, 2.0);
  const double t = hoop.t_wp - 0.75;
  // near_start.yaml's task: 0.6 m level.
  EXPECT_EQ(crossing.choose(at_rest({-0.6, 0, 2.0}), t, hoop, kEnvelope.thrust_max, true),
            hoop.t_wp);
}

// climb.yaml's task: the quad waits at 1.6 m and the hoop comes down through 2.4 m.
TEST(CrossingTime, AQuadThatCannotClimbInTimeMeetsTheHoopLower) {
  const auto hoop = thrown(2.9, 2.4);
  const model::State x = at_rest({-1, 0, 1.6});
  const double t = hoop.t_wp - 0.75;
  ASSERT_GT(reach_usage(x, t, hoop, hoop.t_wp, kEnvelope), CrossingTime::kUsageMax);

  CrossingTime crossing(kEnvelope, 1.6, 2.4);
  const double t_c = crossing.choose(x, t, hoop, kEnvelope.thrust_max, true);
  EXPECT_GT(t_c, hoop.t_wp);
  EXPECT_LE(reach_usage(x, t, hoop, t_c, kEnvelope), CrossingTime::kUsageMax);
  // The nearest such time: a knot earlier is still out of reach.
  EXPECT_GT(reach_usage(x, t, hoop, t_c - CrossingTime::kStep, kEnvelope), CrossingTime::kUsageMax);
  EXPECT_LT(centre_height(hoop, t_c), 2.4);
  EXPECT_GE(centre_height(hoop, t_c), crossing.lowest());
}

TEST(CrossingTime, NothingInReachTakesTheLeastOutOfReachWithinTheBand) {
  const auto hoop = thrown(2.5, 2.0);
  const model::State x = at_rest({-4, 0, 2.0});  // 4 m in 0.75 s: never
  const double t = hoop.t_wp - 0.75;
  CrossingTime crossing(kEnvelope, 2.0, 2.0);
  EXPECT_DOUBLE_EQ(crossing.lowest(), 2.0 - CrossingTime::kBelow);
  EXPECT_DOUBLE_EQ(crossing.highest(), 2.0);
  const double t_c = crossing.choose(x, t, hoop, kEnvelope.thrust_max, true);
  const double usage = reach_usage(x, t, hoop, t_c, kEnvelope);
  EXPECT_GT(usage, CrossingTime::kUsageMax);
  EXPECT_LT(usage, reach_usage(x, t, hoop, hoop.t_wp, kEnvelope));
  // The band's lowest height bounds it: the hoop is not followed to the floor.
  EXPECT_GE(centre_height(hoop, t_c), crossing.lowest() - 1e-9);
  EXPECT_LT(centre_height(hoop, t_c - CrossingTime::kStep), 2.0);
  EXPECT_LT(centre_height(hoop, t_c + CrossingTime::kStep), crossing.lowest());
}

TEST(CrossingTime, AChoiceIsKeptWhileInReachAndForgottenAtTheNextTrial) {
  const auto hoop = thrown(2.9, 2.4);
  CrossingTime crossing(kEnvelope, 1.6, 2.4);
  const double t = hoop.t_wp - 0.75;
  const double first = crossing.choose(at_rest({-1, 0, 1.6}), t, hoop, kEnvelope.thrust_max, true);
  ASSERT_GT(first, hoop.t_wp);

  // 0.2 s on, climbing and dashing: from here a fresh choice would be 0.1 s earlier, nearer the
  // passage, and the kept one is still in reach.
  model::State x = at_rest({-0.5, 0, 1.8});
  x.segment<3>(model::kVel) = Vector3d(1.0, 0, 0.6);
  const double later = t + 0.2;
  ASSERT_LE(reach_usage(x, later, hoop, first, kEnvelope), CrossingTime::kUsageMax);
  CrossingTime fresh(kEnvelope, 1.6, 2.4);
  ASSERT_LT(fresh.choose(x, later, hoop, kEnvelope.thrust_max, true), first - 0.05);
  EXPECT_EQ(crossing.choose(x, later, hoop, kEnvelope.thrust_max, false), first);
  // A new trial starts afresh.
  EXPECT_EQ(crossing.choose(x, later, hoop, kEnvelope.thrust_max, true),
            fresh.choose(x, later, hoop, kEnvelope.thrust_max, true));
}

TEST(CrossingTime, ALowerThrustLimitMovesTheCrossing) {
  const auto hoop = thrown(2.9, 2.4);
  const model::State x = at_rest({-1, 0, 1.6});
  const double t = hoop.t_wp - 0.75;
  CrossingTime crossing(kEnvelope, 1.6, 2.4);
  const double nominal = crossing.choose(x, t, hoop, kEnvelope.thrust_max, true);
  // A weak vehicle's learned scale lowers the plan's limit: it needs longer.
  EXPECT_GT(crossing.choose(x, t, hoop, 0.36, true), nominal);
}

TEST(CrossingTime, RefusesHeightsThatAreNotNumbersAndAnEnvelopeThatCannotHover) {
  EXPECT_THROW(CrossingTime(kEnvelope, NAN, 2.0), std::invalid_argument);
  ReachEnvelope none = kEnvelope;
  none.thrust_max = 0.3;  // below the 0.314 N hover
  EXPECT_THROW(CrossingTime(none, 2.0, 2.0), std::invalid_argument);
}

// A first (cold) plan request from rest at the settings' start, `lead` s before the hoop's
// passage, the hoop observed on its projectile with its normal along x.
PlanRequest cold_request_at_rest(const PipelineSettings& s,
                                 const slq::ProjectileWaypoint::Params& hoop, double lead) {
  PlanRequest r;
  r.t = hoop.t_wp - lead;
  r.x0 = at_rest(s.start);
  r.hoop = {r.t,
            slq::ProjectileWaypoint::centre(hoop, r.t),
            hoop.velocity - Vector3d(0, 0, kG * r.t),
            {1, 0, 0}};
  r.cold = true;
  r.thrust_max = s.vehicle.thrust_max;
  return r;
}

// The planner task: with the rule `reachable` its plan aims at the moved crossing and says
// where the passage is; with `passage` it aims at the passage, as the paper did.
TEST(Replanner, AimsAtTheReachableCrossingOrAtThePassageByTheRule) {
  for (const CrossingRule rule : {CrossingRule::kReachable, CrossingRule::kPassage}) {
    PipelineSettings s = hoop::testing::shipped_settings();
    s.start = {-2, 0, 2};  // far_start.yaml's
    s.goal = {1, 0, 2};
    s.crossing = rule;
    Replanner replanner(s);
    const auto hoop = thrown(2.5, 2.0);
    const PlanRequest r = cold_request_at_rest(s, hoop, 0.75);
    const PlanOutcome o = replanner.solve(r);
    ASSERT_EQ(o.status, PlanStatus::kSolved);
    EXPECT_NEAR(o.waypoint.t_passage, hoop.t_wp, 1e-9);
    if (rule == CrossingRule::kPassage) {
      EXPECT_EQ(o.waypoint.t_wp, o.waypoint.t_passage);
    } else {
      EXPECT_GT(o.waypoint.t_wp, o.waypoint.t_passage + 0.05) << "2 m in 0.75 s is out of reach";
    }
  }
}

// And its plan asks the pass speed of the rule (core/flight/pass_speed.hpp) at the crossing it
// aims at: more than the least for a dash from 2 m; the rule's most where a share of 1.5
// would ask more (a speed neither the predictor nor the shipped rule gives).
TEST(Replanner, AsksThePassSpeedOfItsRule) {
  for (const double share : {0.7, 1.5}) {
    PipelineSettings s = hoop::testing::shipped_settings();
    s.start = {-2, 0, 2};
    s.goal = {1, 0, 2};
    s.pass_speed_share = share;
    s.pass_speed_max = share > 1.0 ? 2.2 : 4.0;
    Replanner replanner(s);
    const auto hoop = thrown(2.5, 2.0);
    const PlanRequest r = cold_request_at_rest(s, hoop, 1.0);
    const PlanOutcome o = replanner.solve(r);
    ASSERT_EQ(o.status, PlanStatus::kSolved);
    const double expected =
        pass_speed(r.x0, r.t, o.waypoint, {s.pass_speed, share, s.pass_speed_max});
    EXPECT_DOUBLE_EQ(o.waypoint.pass_speed, expected);
    if (share < 1.0) {
      EXPECT_GT(o.waypoint.pass_speed, s.pass_speed + 0.5) << "2 m in about 1 s";
    } else {
      EXPECT_DOUBLE_EQ(o.waypoint.pass_speed, 2.2);
    }
  }
}

}  // namespace
}  // namespace hoop::flight
