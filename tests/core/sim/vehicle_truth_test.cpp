// The scenario's vehicle section drawn into the truth the world flies, and the world's use of
// it: the plant from the drawn vehicle, the cameras on the marker body, the other draws as a
// scenario without the section makes them.

#include "core/sim/vehicle_truth.hpp"

#include <gtest/gtest.h>

#include "core/sim/sim_world.hpp"
#include "tests/shipped_settings.hpp"

namespace hoop::sim {
namespace {

Scenario throwing_scenario() {
  Scenario sc;
  sc.quad.start = {-1, 0, 2};
  sc.quad.goal = {1, 0, 2};
  sc.quad.radius = 0.065;
  sc.hoop.radius = 0.44;
  sc.hoop.tube_radius = 0.01;
  sc.task.start_threshold = 1.5;
  sc.task.passage_height = 2.0;
  sc.hoop.release.position = {Distribution::normal(0, 0.1), Distribution::normal(0, 0.1),
                              Distribution::fixed(1.1)};
  sc.hoop.release.apex_height = Distribution::uniform(2.3, 2.7);
  sc.hoop.release.yaw_deg = Distribution::normal(0, 5);
  sc.mocap.latency_s = Distribution::uniform(0.004, 0.008);
  return sc;
}

TEST(VehicleTruth, TheDefaultSectionIsTheNominalVehicleAndDrawsNothing) {
  const model::QuadParams nominal = hoop::testing::shipped_vehicle();
  const RotorParams rotors = hoop::testing::shipped_rotors();
  Rng rng(7);
  const Rng before = rng;
  const VehicleTruth t = draw_vehicle_truth(Scenario::Vehicle{}, nominal, rotors, rng);
  EXPECT_EQ(rng, before);
  EXPECT_EQ(t.body, nominal);
  EXPECT_DOUBLE_EQ(t.rotors.time_constant, rotors.time_constant);
  EXPECT_DOUBLE_EQ(t.rotors.thrust_scale, 1.0);
  EXPECT_EQ(t.marker_offset, Eigen::Vector3d::Zero());
  EXPECT_EQ(t.release, (firmware::Release{2026, 8}));
  EXPECT_DOUBLE_EQ(t.battery_charge, 1.0);
}

TEST(VehicleTruth, EachFactorActsOnItsNominal) {
  Scenario::Vehicle v;
  v.mass_factor = Distribution::fixed(1.1);
  v.thrust_scale = Distribution::fixed(0.85);
  v.motor_lag_s = Distribution::fixed(0.09);
  v.inertia_factor = Distribution::fixed(0.9);
  v.marker_offset = {Distribution::fixed(0.01), Distribution::fixed(-0.005),
                     Distribution::fixed(0.02)};
  v.firmware = "2025.02";
  v.battery_charge = Distribution::fixed(0.6);
  model::QuadParams nominal = hoop::testing::shipped_vehicle();
  nominal.mass = 0.030;
  RotorParams rotors = hoop::testing::shipped_rotors();
  rotors.time_constant = 0.05;
  Rng rng(1);
  const VehicleTruth t = draw_vehicle_truth(v, nominal, rotors, rng);
  EXPECT_DOUBLE_EQ(t.body.mass, 0.033);
  EXPECT_DOUBLE_EQ(t.rotors.thrust_scale, 0.85);
  EXPECT_DOUBLE_EQ(t.rotors.time_constant, 0.09);
  EXPECT_TRUE(t.body.inertia.isApprox(0.9 * nominal.inertia));
  EXPECT_EQ(t.marker_offset, Eigen::Vector3d(0.01, -0.005, 0.02));
  EXPECT_EQ(t.release, (firmware::Release{2025, 2}));
  EXPECT_DOUBLE_EQ(t.battery_charge, 0.6);
  EXPECT_EQ(t.body.drag, nominal.drag) << "what the section does not name stays nominal";
  EXPECT_EQ(t.rotors.drag, rotors.drag);
  EXPECT_EQ(t.rotors.yaw_torque_per_thrust, rotors.yaw_torque_per_thrust);
}

TEST(VehicleTruth, WideDrawsStayPhysical) {
  Scenario::Vehicle v;
  v.mass_factor = Distribution::normal(1.0, 5.0);
  v.motor_lag_s = Distribution::normal(0.06, 1.0);
  v.battery_charge = Distribution::normal(0.5, 3.0);
  const model::QuadParams nominal = hoop::testing::shipped_vehicle();
  Rng rng(3);
  for (int i = 0; i < 200; ++i) {
    const VehicleTruth t = draw_vehicle_truth(v, nominal, hoop::testing::shipped_rotors(), rng);
    ASSERT_GE(t.body.mass, kMinFactor * nominal.mass);
    ASSERT_GE(t.rotors.time_constant, 0.0);
    ASSERT_GE(t.battery_charge, 0.0);
    ASSERT_LE(t.battery_charge, 1.0);
  }
}

TEST(VehicleTruth, UniformDrawsSpanTheirRange) {
  Scenario::Vehicle v;
  v.thrust_scale = Distribution::uniform(0.85, 1.15);
  Rng rng(11);
  double lo = 10, hi = 0;
  for (int i = 0; i < 400; ++i) {
    const double s = draw_vehicle_truth(v, {}, {}, rng).rotors.thrust_scale;
    lo = std::min(lo, s);
    hi = std::max(hi, s);
  }
  EXPECT_GE(lo, 0.85);
  EXPECT_LT(lo, 0.87);
  EXPECT_LE(hi, 1.15);
  EXPECT_GT(hi, 1.13);
}

TEST(VehicleTruth, AnUnparsableReleaseIsAPreconditionNamingIt) {
  Scenario::Vehicle v;
  v.firmware = "dirty";
  Rng rng(1);
  try {
    (void)draw_vehicle_truth(v, {}, {}, rng);
    FAIL() << "no check";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("'dirty'"), std::string::npos) << e.what();
  }
}

// The vehicle is drawn after everything else: a scenario gaining a vehicle section keeps its
// throws and latencies trial by trial.
TEST(VehicleTruth, TheWorldDrawsItLastAndFliesIt) {
  const Scenario plain = throwing_scenario();
  Scenario mismatched = plain;
  mismatched.vehicle.mass_factor = Distribution::uniform(0.9, 1.1);
  mismatched.vehicle.motor_lag_s = Distribution::uniform(0.04, 0.09);
  const model::QuadParams nominal = hoop::testing::shipped_vehicle();
  for (int i = 0; i < 5; ++i) {
    const SimWorld a(plain, nominal, hoop::testing::shipped_rotors(), trial_rng(1, i));
    const SimWorld b(mismatched, nominal, hoop::testing::shipped_rotors(), trial_rng(1, i));
    EXPECT_EQ(a.draw().hoop.position, b.draw().hoop.position);
    EXPECT_EQ(a.draw().hoop.apex_height, b.draw().hoop.apex_height);
    EXPECT_EQ(a.draw().mocap_latency, b.draw().mocap_latency);
    EXPECT_EQ(a.draw().vehicle.body.mass, nominal.mass);
    EXPECT_NE(b.draw().vehicle.body.mass, nominal.mass);
    EXPECT_GE(b.draw().vehicle.rotors.time_constant, 0.04);
  }
}

// The cameras see the marker body: the plant's position plus the attitude-rotated offset.
TEST(VehicleTruth, MocapReportsTheMarkerBodyNotTheCentreOfMass) {
  Scenario sc = throwing_scenario();
  sc.mocap.latency_s = Distribution::fixed(0.0);
  sc.vehicle.marker_offset = {Distribution::fixed(0.01), Distribution::fixed(0.0),
                              Distribution::fixed(0.02)};
  SimWorld world(sc, hoop::testing::shipped_vehicle(), hoop::testing::shipped_rotors(),
                 trial_rng(1, 0));
  std::optional<flight::MocapFrame> last;
  world.advance(
      0.05, [&](const flight::MocapFrame& f) { last = f; }, [] {});
  ASSERT_TRUE(last && last->quad.valid);
  const Eigen::Vector3d expected =
      world.plant().position() + world.plant().attitude() * Eigen::Vector3d(0.01, 0, 0.02);
  EXPECT_LT((last->quad.position - expected).norm(), 5e-3) << "within the mocap noise";
  EXPECT_GT((last->quad.position - world.plant().position()).norm(), 0.015);
}

}  // namespace
}  // namespace hoop::sim
