// The pipeline flying the simulated Crazyflie in virtual time on mocap as a real system gives
// it: noise per axis, attitude noise, jittered frame spacing and a marker swap (one frame tens
// of centimetres off). The take-off must settle, the hover hold, a throw be seen and a trial
// start with a hoop velocity the predictor can aim by.

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <random>
#include <utility>

#include "core/flight/flight_pipeline.hpp"
#include "core/sim/crazyflie_plant.hpp"
#include "io/wire/crtp_commander.hpp"
#include "tests/core/slq/slq_fixtures.hpp"
#include "tests/shipped_settings.hpp"

namespace hoop::flight {
namespace {

using trial::Event;
using trial::State;

struct Flown {
  double tracking_at = -1.0;      // s the trial started (-1: never)
  double height_error = 1e9;      // true height minus the hover point then (m)
  double hoop_speed_error = 1e9;  // the first request's hoop velocity against the truth (m/s)
  long outliers = 0;
  double thrust_scale = 1.0;
};

Flown fly(double sigma, double attitude_deg, double thrust_truth = 1.0, bool learn = true,
          double mass_factor = 1.0) {
  sim::RotorParams rotors = hoop::testing::shipped_rotors();
  PipelineSettings s = hoop::testing::shipped_settings();
  s.planner = slq::testing::sim_settings();
  // The current firmware's power path, the plant's (2026.08): nominal is the truth unless the
  // test scales the rotors.
  s.thrust_map = firmware::ThrustMap(firmware::PowerPath::kLinear120, {});
  s.learn_thrust_scale = learn;
  rotors.thrust_scale = thrust_truth;
  model::QuadParams body = s.vehicle;
  body.mass *= mass_factor;
  sim::CrazyfliePlant plant(body, rotors);
  plant.reset({-1, 0, 0});
  FlightPipeline pipeline(s);

  std::mt19937 rng(5);
  std::normal_distribution<double> noise(0.0, 1.0);
  std::uniform_real_distribution<double> jitter(-0.002, 0.002);
  const auto noisy = [&](const Eigen::Vector3d& p) {
    return Eigen::Vector3d(p + sigma * Eigen::Vector3d(noise(rng), noise(rng), noise(rng)));
  };
  const double a = attitude_deg * M_PI / 180.0;
  const Eigen::Vector3d g(0, 0, -9.81), hand(0, 0, 1.1), throw_velocity(0, 0, 5.2);
  double thrown_at = -1.0, next_frame = 0.0, next_tick = 0.0;
  int frames = 0;
  Flown out;
  for (int step = 1; step <= 20000 && out.tracking_at < 0.0; ++step) {
    const double t = step * 1e-3;
    plant.advance_to(t);
    if (t >= next_frame) {
      MocapFrame f;
      f.capture_time = next_frame;
      f.quad.valid = true;
      f.quad.position = noisy(plant.position());
      if (++frames == 300) f.quad.position.x() += 0.3;  // a marker swap, in the climb
      f.quad.attitude = plant.attitude() *
                        Eigen::AngleAxisd(a * noise(rng), Eigen::Vector3d::UnitX()) *
                        Eigen::AngleAxisd(a * noise(rng), Eigen::Vector3d::UnitY());
      const double flying = thrown_at < 0.0 ? 0.0 : std::max(0.0, t - thrown_at);
      f.hoop.valid = true;
      f.hoop.position = noisy(hand + throw_velocity * flying + 0.5 * flying * flying * g);
      pipeline.on_mocap(f);
      next_frame += 1.0 / 120.0 + jitter(rng);
    }
    if (t + 1e-9 < next_tick) continue;
    next_tick += 0.01;
    if (t > 0.1 && pipeline.state() == State::kDisarmed) {
      if (!pipeline.command(Event::kArm)) break;  // never tracking: the caller fails
      (void)pipeline.command(Event::kTakeoff);
    }
    if (pipeline.state() == State::kHovering && thrown_at < 0.0) {
      (void)pipeline.command(Event::kTrigger);
      thrown_at = t + 1.0;
    }
    plant.receive(io::wire::to_legacy(pipeline.tick(t), s.thrust_map));
    if (pipeline.state() == State::kTracking) {
      out.tracking_at = t;
      out.height_error = plant.position().z() - s.start.z();
      const auto request = pipeline.take_plan_request();
      if (request) {
        const double flying = request->hoop.t - thrown_at;
        out.hoop_speed_error = (request->hoop.velocity - (throw_velocity + g * flying)).norm();
      }
    }
  }
  out.outliers = pipeline.stats().outliers;
  out.thrust_scale = pipeline.stats().thrust_scale;
  return out;
}

// Known failure before the fit: at 1 mm no take-off ever counted as settled (0 replans).
TEST(NoisyMocap, TakesOffSettlesAndStartsATrialAt1And3mm) {
  for (const double sigma : {0.001, 0.003}) {
    const Flown f = fly(sigma, 1.0);
    std::printf(
        "sigma %.1f mm: tracking at %.2f s, height error %.1f mm, hoop velocity error %.3f m/s, "
        "scale %.3f\n",
        sigma * 1e3, f.tracking_at, f.height_error * 1e3, f.hoop_speed_error, f.thrust_scale);
    ASSERT_GT(f.tracking_at, 0.0) << "sigma " << sigma << ": no trial started";
    EXPECT_LT(f.tracking_at, 8.0) << "sigma " << sigma;
    EXPECT_LT(std::abs(f.height_error), 0.05) << "sigma " << sigma;
    EXPECT_LT(f.hoop_speed_error, 0.2) << "sigma " << sigma << ": the predictor aims by this";
    EXPECT_GE(f.outliers, 1) << "sigma " << sigma << ": the marker swap was believed";
  }
}

// The scale learned in the hover before the throw: a vehicle with 12 % less thrust than its
// map says needs 1 / 0.88 = 1.136 of nominal.
TEST(NoisyMocap, TheThrustScaleIsLearnedInTheHoverBeforeTheThrow) {
  const Flown weak = fly(0.001, 0.5, 0.88);
  ASSERT_GT(weak.tracking_at, 0.0);
  EXPECT_NEAR(weak.thrust_scale, 1.0 / 0.88, 0.03);
  const Flown nominal = fly(0.001, 0.5, 1.0);
  EXPECT_NEAR(nominal.thrust_scale, 1.0, 0.03);
  const Flown off = fly(0.001, 0.5, 0.88, false);
  EXPECT_DOUBLE_EQ(off.thrust_scale, 1.0);
}

// The corners of scenarios/suite/vehicle_mismatch.yaml on the current firmware's power path:
// what holds the hover is true mass over nominal mass times true thrust over nominal map, and
// that is what the scale must learn (light and strong 0.78, heavy and weak 1.29).
// Each flight learns its own scale: a second take-off starts from 1, not from the first
// flight's battery and payload (the scale learned on a weak vehicle, then the vehicle landed,
// armed and taken off again).
TEST(NoisyMocap, EachTakeOffStartsTheThrustScaleAfresh) {
  sim::RotorParams rotors = hoop::testing::shipped_rotors();
  rotors.thrust_scale = 0.88;
  PipelineSettings s = hoop::testing::shipped_settings();
  s.planner = slq::testing::sim_settings();
  s.thrust_map = firmware::ThrustMap(firmware::PowerPath::kLinear120, {});
  sim::CrazyfliePlant plant(s.vehicle, rotors);
  plant.reset({-1, 0, 0});
  FlightPipeline pipeline(s);
  double learned = 0.0, at_second_takeoff = 0.0;
  int takeoffs = 0;
  for (int step = 1; step <= 40000 && takeoffs < 2; ++step) {
    const double t = step * 1e-3;
    plant.advance_to(t);
    if (step % 8 == 0) {
      MocapFrame f;
      f.capture_time = t;
      f.quad.valid = true;
      f.quad.position = plant.position();
      f.quad.attitude = plant.attitude();
      f.hoop.valid = true;  // on its stand: arming needs it seen
      f.hoop.position = {0, 0, 0.5};
      pipeline.on_mocap(f);
    }
    if (step % 10 != 0) continue;
    if (pipeline.state() == State::kDisarmed && t > 0.1) {
      ASSERT_TRUE(pipeline.command(Event::kArm));
      ASSERT_TRUE(pipeline.command(Event::kTakeoff));
      if (++takeoffs == 2) at_second_takeoff = pipeline.stats().thrust_scale;
    }
    if (pipeline.state() == State::kHovering && learned == 0.0 && t > 8.0) {
      learned = pipeline.stats().thrust_scale;
      ASSERT_TRUE(pipeline.command(Event::kLand));
    }
    plant.receive(io::wire::to_legacy(pipeline.tick(t), s.thrust_map));
  }
  ASSERT_EQ(takeoffs, 2) << "the vehicle did not land and take off again";
  EXPECT_NEAR(learned, 1.0 / 0.88, 0.03) << "learned in the first hover";
  EXPECT_DOUBLE_EQ(at_second_takeoff, 1.0);
}

TEST(NoisyMocap, TheLearnedScaleIsTheMassAndThrustMismatchTogether) {
  for (const auto& [mass, thrust] : {std::pair{1.1, 0.85}, std::pair{0.9, 1.15}}) {
    const Flown f = fly(0.001, 0.5, thrust, true, mass);
    ASSERT_GT(f.tracking_at, 0.0) << "mass " << mass << ", thrust " << thrust;
    EXPECT_NEAR(f.thrust_scale, mass / thrust, 0.03) << "mass " << mass << ", thrust " << thrust;
  }
}

// What the scale learns it takes over from the altitude integral. A take-off flown against the
// nominal scale winds the integral up (a strong vehicle overshoots, a weak one lags); left to
// unwind on its own (kp / ki = 4 s), it held these two corners 85-92 mm off their hover point
// when the trial started, just over a second into the hover, and took thrust from the dash
// (docs/performance.md). Drained into the scale they start within 50 mm (30-44 mm here).
TEST(NoisyMocap, TheTrialStartsNearTheHoverPointOnAMismatchedVehicle) {
  for (const auto& [mass, thrust] : {std::pair{1.1, 0.85}, std::pair{0.9, 1.15}}) {
    const Flown f = fly(0.001, 0.5, thrust, true, mass);
    std::printf("mass %.2f, thrust %.2f: height error %.1f mm\n", mass, thrust,
                f.height_error * 1e3);
    ASSERT_GT(f.tracking_at, 0.0) << "mass " << mass << ", thrust " << thrust;
    EXPECT_LT(std::abs(f.height_error), 0.05) << "mass " << mass << ", thrust " << thrust;
  }
}

}  // namespace
}  // namespace hoop::flight
