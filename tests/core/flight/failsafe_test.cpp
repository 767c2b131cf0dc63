// The flight pipeline's failsafes in virtual time: what it flies when the quad's mocap stops
// (in flight and while landing), when mocap stalls for less than the limit, when a take-off
// does not happen, when a landing leaves the geofence, and when the vehicle's link or battery
// reports a fault (docs/failsafes.md).

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "core/firmware/thrust_map.hpp"
#include "core/flight/blind_descent.hpp"
#include "core/flight/flight_pipeline.hpp"
#include "tests/core/slq/slq_fixtures.hpp"
#include "tests/shipped_settings.hpp"

namespace hoop::flight {
namespace {

using trial::Event;
using trial::State;

PipelineSettings settings() {
  PipelineSettings s = hoop::testing::shipped_settings();
  s.planner = slq::testing::sim_settings();
  return s;
}

MocapFrame frame(double t, const Eigen::Vector3d& quad) {
  MocapFrame f;
  f.capture_time = t;
  f.quad.valid = true;
  f.quad.position = quad;
  f.hoop.valid = true;
  f.hoop.position = {0, 0, 1.1};
  return f;
}

// A pipeline hovering at the start point (frames every 10 ms there), at time t.
struct Hovering {
  explicit Hovering(PipelineSettings s = settings()) : pipeline(s) {
    const Eigen::Vector3d start = s.start;
    const Eigen::Vector3d floor(start.x(), start.y(), 0.0);
    for (; t < 0.05; t += 0.01) pipeline.on_mocap(frame(t, floor));
    EXPECT_TRUE(pipeline.command(Event::kArm));
    EXPECT_TRUE(pipeline.command(Event::kTakeoff));
    // The quad follows the take-off's climb (0.6 m/s), then holds the start.
    const double length = (start - floor).norm();
    for (int i = 0; i < 1000 && pipeline.state() == State::kTakingOff; ++i) {
      steady(floor + (start - floor) * std::min(1.0, 0.6 * i * 0.01 / length), 1);
    }
    steady(start, 50);
    EXPECT_EQ(pipeline.state(), State::kHovering);
  }
  void steady(const Eigen::Vector3d& at, int ticks) {
    for (int i = 0; i < ticks; ++i) {
      pipeline.on_mocap(frame(t, at));
      last = pipeline.tick(t);
      t += 0.01;
    }
  }
  FlightPipeline pipeline;
  double t = 0.0;
  control::AttitudeCommand last;
};

// The pipeline's commands are core's (N, rad); the shipped power path's command unit is
// 0.48 N / 65535 of collective thrust, so 1000 units are about 7.3 mN.
constexpr double kDegree = M_PI / 180.0;
double hover_thrust(const PipelineSettings& s) {
  return s.vehicle.hover_thrust();
}

BlindStart at_rest(double height) {
  BlindStart b;
  b.height = height;
  b.used_hover = b.nominal_hover = 0.3;
  b.drag_per_mass = 0.27;
  b.g = 9.81;
  return b;
}

TEST(BlindDescent, ThePushThenAHoldThatKeepsFallingThenTheStop) {
  const BlindDescentProfile p;
  const BlindPlan plan = plan_blind_descent(p, at_rest(2.0));
  const double hover = 0.3;
  EXPECT_EQ(plan.climb_brake, 0.0);
  EXPECT_EQ(plan.tilt_time, 0.0);
  EXPECT_DOUBLE_EQ(blind_descent(p, plan, 0.0).command.thrust, 0.9 * hover);
  EXPECT_DOUBLE_EQ(blind_descent(p, plan, 0.49).command.thrust, 0.9 * hover);
  EXPECT_DOUBLE_EQ(blind_descent(p, plan, 0.5).command.thrust, 0.96 * hover);
  EXPECT_NEAR(blind_descent(p, plan, 2.5).command.thrust, 0.93 * hover, 1e-12);
  EXPECT_DOUBLE_EQ(blind_fraction(p, 100.0), 0.85) << "never under the floor";
  const BlindCommand mid = blind_descent(p, plan, 1.0);
  EXPECT_FALSE(mid.done);
  EXPECT_EQ(mid.command.roll, 0.0);
  EXPECT_EQ(mid.command.pitch, 0.0);
  EXPECT_EQ(mid.command.yaw_rate, 0.0);
  EXPECT_FALSE(blind_descent(p, plan, plan.stop_at - 1e-6).done);
  const BlindCommand end = blind_descent(p, plan, plan.stop_at);
  EXPECT_TRUE(end.done);
  EXPECT_EQ(end.command.thrust, 0.0);
}

// The touchdown time is the profile's own kinematics: an independent integration (finer
// steps, written out) lands on the floor at the same time, for a right hover estimate and for
// one 4 % high; the stop waits for the slow one.
TEST(BlindDescent, TheStopWaitsForAVehicleWhoseHoverEstimateIsFourPercentHigh) {
  const BlindDescentProfile p;
  const double g = 9.81, k = 0.27;
  for (const double high : {0.0, 0.04}) {
    for (const double h : {0.05, 0.5, 1.0, 2.0, 3.0}) {
      double z = h, v = 0.0, t = 0.0;
      const double dt = 1e-5;
      while (z > 0.0) {
        const double f = t < 0.5 ? 0.9 : std::max(0.85, 0.96 - 0.015 * (t - 0.5));
        v += ((f * (1.0 + high) - 1.0) * g - k * v) * dt;
        z += v * dt;
        t += dt;
      }
      EXPECT_NEAR(blind_touchdown_time(p, h, g, k, high), t, 3e-3) << "from " << h << " m";
    }
  }
  // From 2 m: about 2.8 s with a right estimate (drag included).
  EXPECT_NEAR(blind_touchdown_time(p, 2.0, g, k), 2.8, 0.1);
  const BlindPlan plan = plan_blind_descent(p, at_rest(2.0));
  EXPECT_NEAR(plan.stop_at, blind_touchdown_time(p, 2.0, g, k, 0.04) + 0.5, 1e-12);
  EXPECT_GT(blind_touchdown_time(p, 2.0, g, k, 0.04), blind_touchdown_time(p, 2.0, g, k) + 0.8);
}

// Issue 13's harness: mocap lost in a take-off's climb left the vehicle coasting up to 8 m on
// a wound-up hover estimate. The climb is braked first, and the estimate kept near nominal.
TEST(BlindDescent, AClimbIsBrakedFirstAndTheHoverEstimateIsKeptNearNominal) {
  const BlindDescentProfile p;
  BlindStart s = at_rest(0.6);
  s.velocity = {0.0, 0.0, 2.4};  // 2.4 m/s up: 0.6 · g · (1 − 0.6)... about 0.61 s of brake
  s.used_hover = 0.45;           // 50 % over nominal: the integral of a climb
  const BlindPlan plan = plan_blind_descent(p, s);
  EXPECT_NEAR(plan.hover, 0.3 * 1.15, 1e-12);
  EXPECT_NEAR(plan.climb_brake, 2.4 / (9.81 * 0.4), 1e-12);
  EXPECT_DOUBLE_EQ(blind_descent(p, plan, 0.3).command.thrust, 0.6 * plan.hover);
  EXPECT_DOUBLE_EQ(blind_descent(p, plan, plan.climb_brake + 0.1).command.thrust, 0.9 * plan.hover);
  // Simulated with the profile's own kinematics (the plan's hover estimate 15 % high): the
  // vehicle tops out under 1.5 m and is down before the stop.
  double z = s.height, v = s.velocity.z(), top = z, t = 0.0;
  while (z > 0.0 && t < plan.stop_at) {
    v += (blind_descent(p, plan, t).command.thrust / 0.3 * 9.81 / 1.15 - 9.81 - 0.27 * v) * 1e-3;
    z += v * 1e-3;
    top = std::max(top, z);
    t += 1e-3;
  }
  EXPECT_LT(top, 1.5);
  EXPECT_LE(z, 0.0) << "still " << z << " m up when the motors stop at " << plan.stop_at << " s";
}

// A descent already under way gets only the rest of the push: none at the push's own final
// speed (0.49 m/s), half at half of it. A loss in a trial's descending pass (GoalHover)
// touched down at 1.9 m/s with the whole push on top.
TEST(BlindDescent, ADescentUnderWayGetsOnlyTheRestOfThePush) {
  const BlindDescentProfile p;
  BlindStart s = at_rest(2.0);
  const double pushed = 9.81 * 0.1 * 0.5;
  s.velocity = {0.0, 0.0, -pushed};
  const BlindPlan none = plan_blind_descent(p, s);
  EXPECT_NEAR(none.push, 0.0, 1e-12);
  EXPECT_DOUBLE_EQ(blind_descent(p, none, 0.0).command.thrust, 0.96 * 0.3) << "straight to hold";
  s.velocity.z() = -pushed / 2;
  EXPECT_NEAR(plan_blind_descent(p, s).push, 0.25, 1e-12);
  s.velocity.z() = 1.0;  // climbing: braked first, then the whole push
  EXPECT_DOUBLE_EQ(plan_blind_descent(p, s).push, 0.5);
}

// Mocap lost at 1.8 m just after a descending pass, 1 m/s down: the hold alone would reach the
// floor at about 1.8 m/s. The descent is braked at 125 % of hover to the push's final speed,
// then held, and touches down well under that.
TEST(BlindDescent, AFastDescentIsBrakedFirst) {
  const BlindDescentProfile p;
  BlindStart s = at_rest(1.8);
  s.velocity = {0.0, 0.0, -1.0};
  const BlindPlan plan = plan_blind_descent(p, s);
  const double pushed = 9.81 * 0.1 * 0.5;
  EXPECT_NEAR(plan.descent_brake, (1.0 - pushed) / (9.81 * 0.25), 1e-12);
  EXPECT_NEAR(plan.push, 0.0, 1e-12);
  EXPECT_DOUBLE_EQ(blind_descent(p, plan, 0.1).command.thrust, 1.25 * plan.hover);
  EXPECT_NEAR(blind_descent(p, plan, plan.descent_brake + 0.01).command.thrust, 0.96 * plan.hover,
              1e-3)
      << "then the hold";
  // Flown on the profile's kinematics with a right hover estimate (and vertical drag).
  double z = s.height, v = s.velocity.z(), t = 0.0;
  while (z > 0.0 && t < plan.stop_at) {
    v += (blind_descent(p, plan, t).command.thrust / 0.3 * 9.81 - 9.81 - 0.27 * v) * 1e-3;
    z += v * 1e-3;
    t += 1e-3;
  }
  EXPECT_LE(z, 0.0) << "down before the stop";
  EXPECT_LT(-v, 1.6) << "touchdown at " << -v << " m/s";
  s.velocity.z() = -0.4;  // a guided landing's speed: not braked
  EXPECT_EQ(plan_blind_descent(p, s).descent_brake, 0.0);
}

// The fault campaign's GoalHover cut: mocap lost at 1.2 m/s towards +x while the loop was
// braking at 37° back. The blind brake went on against that dash for 0.44 s after it was gone
// and the vehicle touched down at 1.6 m/s backwards. The dash braked is the one it will have
// once level: here none.
TEST(BlindDescent, ADashTheLoopIsAlreadyBrakingIsNotBrakedAgain) {
  const BlindDescentProfile p;
  BlindStart s = at_rest(1.7);
  s.velocity = {1.2, 0.0, -0.5};
  s.pitch = -37.0 * M_PI / 180.0;  // +pitch tilts the thrust to +x: braking is −
  EXPECT_EQ(plan_blind_descent(p, s).tilt_time, 0.0);
  s.pitch = 0.0;  // level at 1.2 m/s: braked as before
  EXPECT_NEAR(plan_blind_descent(p, s).tilt_time, 1.2 / (9.81 * std::tan(p.brake_tilt)), 1e-9);
  s.pitch = 10.0 * M_PI / 180.0;  // still accelerating: more to brake
  EXPECT_GT(plan_blind_descent(p, s).tilt_time, 1.2 / (9.81 * std::tan(p.brake_tilt)));
}

// A dash is braked with a tilt against it, in the vehicle's yaw frame, for as long as its
// deceleration takes, with the tilt's lost lift made good; then level.
TEST(BlindDescent, ADashIsBrakedWithATiltAgainstIt) {
  const BlindDescentProfile p;
  BlindStart s = at_rest(2.0);
  s.velocity = {2.6, 0.0, 0.0};
  const BlindPlan plan = plan_blind_descent(p, s);
  EXPECT_NEAR(plan.tilt_time, 2.6 / (9.81 * std::tan(p.brake_tilt)), 1e-9);
  const BlindCommand c = blind_descent(p, plan, 0.1);
  EXPECT_NEAR(c.command.pitch, -p.brake_tilt, 1e-9) << "+pitch tilts thrust to +x: brake is −";
  EXPECT_NEAR(c.command.roll, 0.0, 1e-12);
  EXPECT_NEAR(c.command.thrust, 0.9 * 0.3 / std::cos(p.brake_tilt), 1e-9);
  EXPECT_EQ(blind_descent(p, plan, plan.tilt_time + 0.01).command.pitch, 0.0);
  // Yawed 90°: +x world is −y in the yaw frame, braked by +roll... tilting thrust to −x world.
  s.yaw = M_PI / 2;
  const BlindCommand yawed = blind_descent(p, plan_blind_descent(p, s), 0.1);
  EXPECT_NEAR(yawed.command.pitch, 0.0, 1e-9);
  EXPECT_NEAR(yawed.command.roll, -p.brake_tilt, 1e-9);
}

// The horizontal drag brakes too: with it the tilt is held for the time v̇ = −g·tan(tilt) − k·v
// takes to stop the dash (an independent integration), shorter than without. Timed without
// it, a quad cut at 3.7 m/s (the fault suite's Committed_ForGood) came back at 1.2 m/s.
TEST(BlindDescent, TheBrakeCountsOnTheDashsDrag) {
  const BlindDescentProfile p;
  BlindStart s = at_rest(2.0);
  s.velocity = {2.9, 0.0, 0.0};
  const double bare = plan_blind_descent(p, s).tilt_time;
  s.horizontal_drag_per_mass = 0.234;  // 7.5e-3 N s/m over 32 g
  const double dragged = plan_blind_descent(p, s).tilt_time;
  double v = 2.9, t = 0.0;
  const double a = 9.81 * std::tan(p.brake_tilt), dt = 1e-6;
  while (v > 0.0) {
    v -= (a + 0.234 * v) * dt;
    t += dt;
  }
  EXPECT_NEAR(dragged, t, 1e-4);
  EXPECT_NEAR(bare, 2.9 / a, 1e-9);
  EXPECT_LT(dragged, bare - 0.1);
}

// The fly-away of issue 13: frames cut during a landing. No position is flown on past the
// limit: the descent goes on blind, never above the hover thrust, then the motors stop.
TEST(Failsafes, MocapLostWhileLandingIsABlindDescentThatStopsTheMotors) {
  Hovering h;
  ASSERT_TRUE(h.pipeline.command(Event::kLand));
  Eigen::Vector3d p = settings().start;
  for (int i = 0; i < 100; ++i) {  // 1 s of guided landing, 0.4 m/s down
    p[2] -= 0.004;
    h.steady(p, 1);
  }
  ASSERT_EQ(h.pipeline.state(), State::kLanding);
  const double lost_at = h.t;  // no frame from here on
  const double hover = hover_thrust(settings());
  bool blind = false;
  double stopped_at = -1.0;
  double reckoned_up = NAN;      // m/s, the vertical velocity the descent started from...
  double reckoned_height = NAN;  // m, ...and its height
  for (int i = 0; i < 1000 && stopped_at < 0.0; ++i) {
    const control::AttitudeCommand sp = h.pipeline.tick(h.t);
    if (h.pipeline.state() == State::kBlindDescent) {
      if (!blind) {
        reckoned_up = h.pipeline.reckoning().velocity().z();
        reckoned_height = h.pipeline.reckoning().position().z();
      }
      blind = true;
      EXPECT_EQ(sp.roll, 0.0);
      EXPECT_EQ(sp.pitch, 0.0);
      EXPECT_EQ(sp.yaw_rate, 0.0);
      EXPECT_LE(sp.thrust, hover) << "at " << h.t - lost_at << " s without mocap";
      EXPECT_GT(sp.thrust, hover / 2);
    } else if (h.pipeline.state() == State::kLanding) {
      EXPECT_LE(h.t - lost_at, settings().mocap_stale + 1e-9) << "flown on stale mocap";
      EXPECT_LE(sp.thrust, settings().thrust_map.collective_max() + 1e-9);
    } else {
      EXPECT_EQ(h.pipeline.state(), State::kEmergency);
      EXPECT_EQ(sp.thrust, 0.0);
      stopped_at = h.t;
    }
    h.t += 0.01;
  }
  EXPECT_TRUE(blind);
  ASSERT_GT(stopped_at, 0.0) << "the blind descent never ended";
  // The profile's touchdown plus the margin, after the stale limit, from the height and
  // vertical velocity the descent started with: the last frame's 1.6 m and 0.4 m/s down,
  // carried on by the loop's commands through the gap. These scripted frames moved down
  // regardless of what was commanded, and the coasting loop, seeing the quad below its
  // reference, asked more than the hover: slower than 0.4 m/s, still descending, and lower
  // than the last frame by what such speeds cover in the stale limit.
  ASSERT_TRUE(std::isfinite(reckoned_up));
  EXPECT_LT(reckoned_up, -0.1);
  EXPECT_GT(reckoned_up, -0.4);
  EXPECT_LT(reckoned_height, 1.6 - 0.1 * settings().mocap_stale);
  EXPECT_GT(reckoned_height, 1.6 - 0.4 * settings().mocap_stale);
  const BlindDescentProfile profile;
  const auto& vehicle = settings().vehicle;
  const double pushed = vehicle.gravity * 0.1 * 0.5;  // the push's own final speed, m/s
  const double push = 0.5 * std::clamp(1.0 + reckoned_up / pushed, 0.0, 1.0);
  EXPECT_NEAR(
      stopped_at - lost_at,
      settings().mocap_stale +
          blind_touchdown_time(profile, reckoned_height, vehicle.gravity,
                               vehicle.drag.z() / vehicle.mass, 0.04, reckoned_up, 0.0, push) +
          profile.margin,
      0.05);
  EXPECT_EQ(h.pipeline.stats().last_fault, flight::Fault::kBlindDescentEnded);
}

TEST(Failsafes, MocapBackDuringTheBlindDescentResumesAGuidedLandingFromWhereTheQuadIs) {
  Hovering h;
  const Eigen::Vector3d start = settings().start;
  for (int i = 0; i < 40; ++i) {  // 0.4 s without frames
    (void)h.pipeline.tick(h.t);
    h.t += 0.01;
  }
  ASSERT_EQ(h.pipeline.state(), State::kBlindDescent);
  EXPECT_EQ(h.pipeline.stats().last_fault, flight::Fault::kMocapStale);
  const Eigen::Vector3d lower = start - Eigen::Vector3d(0, 0, 0.1);
  h.steady(lower, 1);
  EXPECT_EQ(h.pipeline.state(), State::kLanding);
  h.steady(lower, 20);
  EXPECT_EQ(h.pipeline.state(), State::kLanding);
  EXPECT_GT(h.last.thrust, 0.0) << "a guided landing, under way";
}

// A ground station that stalls for less than the limit (a VM freezing a CPU for 100 ms, a
// late mocap host) is ridden out: no fault, and the command stays that of a hover.
TEST(Failsafes, AStallShorterThanTheLimitIsRiddenOut) {
  Hovering h;
  const double stall = settings().mocap_stale - 0.02;
  const double until = h.t + stall;
  for (; h.t < until; h.t += 0.01) (void)h.pipeline.tick(h.t);
  h.steady(settings().start, 50);
  EXPECT_EQ(h.pipeline.state(), State::kHovering);
  EXPECT_EQ(h.pipeline.stats().faults, 0);
  EXPECT_NEAR(h.last.thrust, hover_thrust(settings()), 0.015);
}

// The old extrapolation carried the last velocity forward for as long as frames were missing:
// a quad that was moving fast commanded ever larger corrections. Now it never extrapolates
// beyond the limit, and past it nothing is flown on the position.
TEST(Failsafes, ThePositionIsNeverExtrapolatedBeyondTheLimit) {
  Hovering h;
  Eigen::Vector3d p = settings().start;
  for (int i = 0; i < 10; ++i) {  // moving up at 2 m/s when the frames stop
    p[2] += 0.02;
    h.steady(p, 1);
  }
  double blind_since = -1.0;
  for (int i = 0; i < 300; ++i, h.t += 0.01) {
    const control::AttitudeCommand sp = h.pipeline.tick(h.t);
    EXPECT_LE(std::abs(sp.roll), 1e-3 * kDegree);
    EXPECT_LE(std::abs(sp.pitch), 1e-3 * kDegree);
    if (h.pipeline.state() == State::kBlindDescent) {
      if (blind_since < 0.0) blind_since = h.t;
      // The commands the loop sent through the gap (the least thrust, for a quad 0.2 m over
      // its reference and climbing at 2 m/s) carried the climb over into a fall of about
      // 0.6 m/s: a descent may be braked above the hover, by the profile's share, and only
      // for as long as braking 0.6 m/s to the push's speed takes (about 50 ms); never a climb.
      const double since = h.t - blind_since;
      EXPECT_LE(sp.thrust, (since < 0.1 ? BlindDescentProfile{}.descent_brake_fraction : 1.0) *
                                   hover_thrust(settings()) +
                               1e-9)
          << since << " s into the descent";
    }
  }
  EXPECT_GE(blind_since, 0.0);
  EXPECT_NE(h.pipeline.state(), State::kHovering);
}

TEST(Failsafes, ATakeOffThatDoesNotRiseIsAFaultThatLandsAndDisarms) {
  FlightPipeline pipeline{settings()};
  double t = 0.0;
  const Eigen::Vector3d floor(-1, 0, 0.0);
  for (; t < 0.05; t += 0.01) pipeline.on_mocap(frame(t, floor));
  ASSERT_TRUE(pipeline.command(Event::kArm));
  ASSERT_TRUE(pipeline.command(Event::kTakeoff));
  double faulted_at = -1.0;
  const double started = t;
  for (int i = 0; i < 500 && pipeline.state() != State::kDisarmed; ++i, t += 0.01) {
    pipeline.on_mocap(frame(t, floor));  // the vehicle stays on the floor
    (void)pipeline.tick(t);
    if (faulted_at < 0.0 && pipeline.stats().faults > 0) faulted_at = t;
  }
  ASSERT_GT(faulted_at, 0.0);
  EXPECT_NEAR(faulted_at - started, 3.0, 0.011);
  EXPECT_EQ(pipeline.state(), State::kDisarmed) << "landed: it was on the floor all along";
  EXPECT_EQ(pipeline.stats().last_fault, flight::Fault::kNoResponse);
}

TEST(Failsafes, ATakeOffThatNeverSettlesTimesOut) {
  PipelineSettings s = settings();
  FlightPipeline pipeline{s};
  double t = 0.0;
  for (; t < 0.05; t += 0.01) pipeline.on_mocap(frame(t, {-1, 0, 0}));
  ASSERT_TRUE(pipeline.command(Event::kArm));
  ASSERT_TRUE(pipeline.command(Event::kTakeoff));
  const double started = t;
  double faulted_at = -1.0;
  for (int i = 0; i < 2000 && faulted_at < 0.0; ++i, t += 0.01) {
    pipeline.on_mocap(frame(t, {-1, 0, 1.0}));  // rose, but stuck a metre short
    (void)pipeline.tick(t);
    if (pipeline.stats().faults > 0) faulted_at = t;
  }
  ASSERT_GT(faulted_at, 0.0);
  // The timeout runs from when the climb's reference (0.6 m/s) reached the hover point.
  const double climb = (s.start - Eigen::Vector3d(-1, 0, 0)).norm() / 0.6;
  EXPECT_NEAR(faulted_at - started, climb + s.takeoff_timeout, 0.011);
  EXPECT_EQ(pipeline.state(), State::kLanding);
}

TEST(Failsafes, ALandingThatLeavesTheGeofenceStopsTheMotors) {
  Hovering h;
  ASSERT_TRUE(h.pipeline.command(Event::kLand));
  h.steady(settings().start, 5);
  ASSERT_EQ(h.pipeline.state(), State::kLanding);
  h.steady({-1, 0, 3.6}, 3);  // above the fence's 3.5 m ceiling (believed from its third frame)
  EXPECT_EQ(h.pipeline.state(), State::kEmergency);
  EXPECT_EQ(h.pipeline.stats().last_fault, flight::Fault::kGeofence);
}

// A landing whose reference reached the floor while the quad stays up (it came down on a
// box, or someone holds it) would push its motors for ever: after failsafes.landing_timeout
// they stop, whatever failsafes.action says.
TEST(Failsafes, ALandingThatDoesNotLandStopsTheMotorsAfterTheTimeout) {
  PipelineSettings s = settings();
  ASSERT_EQ(s.failsafe, trial::FailsafeAction::kLand);
  Hovering h{s};
  ASSERT_TRUE(h.pipeline.command(Event::kLand));
  const double box = 0.2;  // m
  Eigen::Vector3d at = s.start;
  double floor_at = -1.0;
  double faulted_at = -1.0;
  for (int i = 0; i < 3000 && faulted_at < 0.0; ++i) {
    at.z() = std::max(box, at.z() - 0.4 * 0.01);
    h.steady(at, 1);
    const double t = h.t - 0.01;
    if (floor_at < 0.0 && h.pipeline.last_tick().reference_position[2] == 0.0) floor_at = t;
    if (h.pipeline.state() != State::kLanding) faulted_at = t;
  }
  ASSERT_GT(floor_at, 0.0) << "the landing's reference reached the floor";
  ASSERT_GT(faulted_at, 0.0);
  EXPECT_NEAR(faulted_at - floor_at, s.landing_timeout, 0.015);
  EXPECT_EQ(h.pipeline.state(), State::kEmergency);
  EXPECT_EQ(h.pipeline.stats().last_fault, flight::Fault::kLandingTimeout);
  EXPECT_EQ(h.last.thrust, 0.0) << "the motors stopped at that tick";

  // A landing that lands is never timed out, however long it was.
  Hovering slow{s};
  ASSERT_TRUE(slow.pipeline.command(Event::kLand));
  Eigen::Vector3d down = s.start;
  for (int i = 0; i < 3000 && slow.pipeline.state() == State::kLanding; ++i) {
    down.z() = std::max(0.0, down.z() - 0.4 * 0.01);
    slow.steady(down, 1);
  }
  EXPECT_EQ(slow.pipeline.state(), State::kDisarmed);
  EXPECT_EQ(slow.pipeline.stats().last_fault, flight::Fault::kNone);
}

// Issue 13: a fall after a link cut was recorded as an ordinary landing. A quad on the floor
// while the landing still had most of its way to go came down by itself, and the record says so.
TEST(Failsafes, AQuadThatReachesTheFloorAheadOfItsLandingFellAndTheRecordSaysSo) {
  Hovering h;
  ASSERT_TRUE(h.pipeline.command(Event::kLand));
  h.steady(settings().start, 10);  // 0.1 s of a 2 m landing at 0.4 m/s
  const Eigen::Vector3d floor(settings().start.x(), settings().start.y(), 0.0);
  h.steady(floor, 30);  // it dropped
  EXPECT_EQ(h.pipeline.state(), State::kDisarmed);
  EXPECT_EQ(h.pipeline.stats().faults, 1);
  EXPECT_EQ(h.pipeline.stats().last_fault, flight::Fault::kFell);

  Hovering calm;
  ASSERT_TRUE(calm.pipeline.command(Event::kLand));
  Eigen::Vector3d p = settings().start;
  while (calm.pipeline.state() == State::kLanding && calm.t < 20.0) {
    p[2] = std::max(0.0, p[2] - 0.004);  // following the landing down
    calm.steady(p, 1);
  }
  EXPECT_EQ(calm.pipeline.state(), State::kDisarmed);
  EXPECT_EQ(calm.pipeline.stats().faults, 0) << flight::to_string(calm.pipeline.stats().last_fault);
}

// Issue 13: one frame 1 m off gave a one-tick 60° tilt command. It is not believed; a body
// that really moved is, from its third frame.
TEST(Failsafes, AOneFrameGlitchIsNotFlownOn) {
  Hovering h;  // (its frames jump from the floor to the hover point: already gated once)
  const long before = h.pipeline.stats().outliers;
  const Eigen::Vector3d start = settings().start;
  h.steady(start + Eigen::Vector3d(1.0, 0, 0), 1);  // a marker swap
  EXPECT_LT(std::abs(h.last.pitch), 3.0 * kDegree);
  EXPECT_LT(std::abs(h.last.roll), 3.0 * kDegree);
  h.steady(start, 20);
  EXPECT_LT(std::abs(h.last.pitch), 3.0 * kDegree);
  EXPECT_EQ(h.pipeline.stats().outliers, before + 1);
  EXPECT_EQ(h.pipeline.state(), State::kHovering);

  h.steady(start + Eigen::Vector3d(0.3, 0, 0), 3);  // it was bumped and stays there
  h.steady(start + Eigen::Vector3d(0.3, 0, 0), 1);
  EXPECT_GT(std::abs(h.last.pitch), 3.0 * kDegree) << "the new position is believed and corrected";
}

// A take-off climbs along a reference at 0.6 m/s instead of stepping to the start: the step
// saturated the motors (thrust 60000, 3.7 m/s up in the harness), and a fault in that climb
// left the vehicle far above its hover. Held on the floor for the first 0.3 s, the command
// stays within half a hover of hover thrust; the old step asked for full thrust at once.
TEST(Failsafes, ATakeOffClimbsAlongAReferenceInsteadOfSteppingToTheStart) {
  const PipelineSettings s = settings();
  FlightPipeline pipeline(s);
  const Eigen::Vector3d floor(s.start.x(), s.start.y(), 0.0);
  double t = 0.0;
  for (; t < 0.05; t += 0.01) pipeline.on_mocap(frame(t, floor));
  ASSERT_TRUE(pipeline.command(Event::kArm));
  ASSERT_TRUE(pipeline.command(Event::kTakeoff));
  const double hover = hover_thrust(s);
  for (int i = 0; i < 30; ++i, t += 0.01) {
    pipeline.on_mocap(frame(t, floor));
    const control::AttitudeCommand sp = pipeline.tick(t);
    EXPECT_LT(sp.thrust, hover * 1.5) << "at " << i * 10 << " ms of take-off";
  }
}

// Frames stop just as a landing starts (its reference goes from still to 0.4 m/s down):
// inside the stale limit the loop coasts on the landing's own reference with the last
// tracking error held, instead of chasing that reference with a position that no longer moves
// (which ramps the command away: the harness's cut at the start of Tracking reached a 60°
// tilt). 0.2 s into the gap the command is still about a hover's.
TEST(Failsafes, AGapInsideTheStaleLimitIsCoastedOnThePlanNotChased) {
  Hovering h;
  ASSERT_TRUE(h.pipeline.command(Event::kLand));
  control::AttitudeCommand end;
  for (int i = 0; i < 20; ++i, h.t += 0.01) end = h.pipeline.tick(h.t);  // 0.2 s, no frames
  ASSERT_EQ(h.pipeline.state(), State::kLanding);
  EXPECT_GT(h.pipeline.stats().coasted_ticks, 10u);
  EXPECT_NEAR(end.thrust, hover_thrust(settings()), 0.011) << "the landing's feed-forward";
}

VehicleHealth health(bool link_alive, double battery_v = NAN) {
  VehicleHealth h;
  h.link_alive = link_alive;
  h.battery_v = battery_v;
  return h;
}

// The link's health as the daemon reports it before each tick: lost in flight, the failsafe
// lands (typed, so the log and the Monte Carlo name it); lost on the ground, nothing flies and
// arming is refused.
TEST(Failsafes, ALostLinkInFlightLandsAndOnTheGroundRefusesArming) {
  Hovering h;
  h.pipeline.on_vehicle(health(false));
  h.steady(h.pipeline.settings().start, 1);
  EXPECT_EQ(h.pipeline.state(), State::kLanding);
  EXPECT_EQ(h.pipeline.stats().last_fault, Fault::kLinkLost);
  EXPECT_EQ(h.pipeline.stats().faults, 1);
  h.steady(h.pipeline.settings().start, 10);
  EXPECT_EQ(h.pipeline.stats().faults, 1) << "the landing goes on: no fault again each tick";

  FlightPipeline ground(settings());
  for (double t = 0.0; t < 0.05; t += 0.01) ground.on_mocap(frame(t, {-1, 0, 0}));
  ground.on_vehicle(health(false));
  const auto refused = ground.command(Event::kArm);
  ASSERT_FALSE(refused);
  EXPECT_EQ(refused.error().reason, "the link to the vehicle is down");
  EXPECT_EQ(ground.last_arm_refusal(), ArmCheck::kLinkUp);
  ground.on_vehicle(health(true));
  EXPECT_TRUE(ground.command(Event::kArm));
  EXPECT_FALSE(ground.last_arm_refusal());
}

TEST(Failsafes, ABatteryBelowTheLandLimitInFlightLands) {
  PipelineSettings s = settings();
  s.battery_land = 3.4;
  Hovering h(s);
  h.pipeline.on_vehicle(health(true, 3.45));
  h.steady(s.start, 5);
  EXPECT_EQ(h.pipeline.state(), State::kHovering) << "above the limit";
  h.pipeline.on_vehicle(health(true, 3.39));
  h.steady(s.start, 1);
  EXPECT_EQ(h.pipeline.state(), State::kLanding);
  EXPECT_EQ(h.pipeline.stats().last_fault, Fault::kBatteryLow);
  EXPECT_EQ(describe(Fault::kBatteryLow), "the battery is below failsafes.battery.land");
}

TEST(Failsafes, ArmingNeedsTheBatteryAtArmMin) {
  PipelineSettings s = settings();
  s.battery_arm_min = 3.8;
  FlightPipeline pipeline(s);
  for (double t = 0.0; t < 0.05; t += 0.01) pipeline.on_mocap(frame(t, {-1, 0, 0}));
  pipeline.on_vehicle(health(true, 3.7));
  EXPECT_FALSE(pipeline.command(Event::kArm));
  EXPECT_EQ(pipeline.last_arm_refusal(), ArmCheck::kBatteryCharged);
  pipeline.on_vehicle(health(true, 3.9));
  EXPECT_TRUE(pipeline.command(Event::kArm));
}

}  // namespace
}  // namespace hoop::flight
