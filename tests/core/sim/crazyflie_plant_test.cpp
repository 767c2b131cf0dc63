#include "core/sim/crazyflie_plant.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "core/firmware/thrust_map.hpp"
#include "tests/shipped_settings.hpp"

namespace hoop::sim {
namespace {

using Eigen::Vector3d;
using firmware::LegacySetpoint;

constexpr double kDeg = M_PI / 180.0;

// The rotors' nominal figures are the config's: unset, the plant is not built.
TEST(Plant, RotorsLeftUnsetAreRefusedByName) {
  const model::QuadParams body = hoop::testing::shipped_vehicle();
  using ::testing::HasSubstr;
  using ::testing::ThrowsMessage;
  EXPECT_THAT([&] { CrazyfliePlant plant(body, RotorParams{}); },
              ThrowsMessage<std::invalid_argument>(HasSubstr("time_constant")));
  RotorParams no_arm = hoop::testing::shipped_rotors();
  no_arm.arm_length = NAN;
  EXPECT_THAT([&] { CrazyfliePlant plant(body, no_arm); },
              ThrowsMessage<std::invalid_argument>(HasSubstr("arm_length")));
}

// So is the body's (the config's vehicle.*, or a truth drawn around it).
TEST(Plant, ABodyLeftUnsetIsRefusedWithItsValue) {
  using ::testing::HasSubstr;
  using ::testing::ThrowsMessage;
  const RotorParams rotors = hoop::testing::shipped_rotors();
  EXPECT_THAT([&] { CrazyfliePlant plant(model::QuadParams{}, rotors); },
              ThrowsMessage<std::invalid_argument>(HasSubstr("body.mass = nan kg")));
  model::QuadParams no_inertia = hoop::testing::shipped_vehicle();
  no_inertia.inertia[1] = NAN;
  EXPECT_THAT([&] { CrazyfliePlant plant(no_inertia, rotors); },
              ThrowsMessage<std::invalid_argument>(HasSubstr("body.inertia")));
  model::QuadParams no_gravity = hoop::testing::shipped_vehicle();
  no_gravity.gravity = NAN;
  EXPECT_THAT([&] { CrazyfliePlant plant(no_gravity, rotors); },
              ThrowsMessage<std::invalid_argument>(HasSubstr("body.gravity = nan")));
}

class PlantTest : public ::testing::Test {
 protected:
  model::QuadParams body = hoop::testing::shipped_vehicle();
  RotorParams rotors = hoop::testing::shipped_rotors();
  CrazyfliePlant plant{body, rotors};

  // The current firmware's (2026.08) power path: thrust linear in the command, 0.120 N per
  // motor at full scale, battery-compensated.
  firmware::ThrustMap map{firmware::PowerPath::kLinear120, {}};
  std::uint16_t hover_thrust() const {
    return static_cast<std::uint16_t>(std::lround(map.command(body.hover_thrust() / 4)));
  }
  // Streams `s` at 100 Hz for `seconds`, as the ground station does, and with it the true pose
  // (a noiseless mocap) unless the vehicle runs on its own estimate.
  bool stream_pose = true;
  void fly(const LegacySetpoint& s, double seconds) {
    const double end = plant.time() + seconds;
    while (plant.time() < end - 1e-9) {
      plant.receive(s);
      if (stream_pose) plant.receive_pose({plant.position(), plant.attitude(), true});
      plant.advance_to(plant.time() + 0.01);
    }
  }
  // Hovering at 2 m on the Kalman estimator fed with the pose (as labs fly), or on the
  // complementary filter with no pose.
  void start_hovering(firmware::Estimator estimator = firmware::Estimator::kKalman) {
    plant.reset({0, 0, 2});
    stream_pose = estimator == firmware::Estimator::kKalman;
    plant.firmware().select_estimator(static_cast<int>(estimator));
    fly(LegacySetpoint{}, 0.05);  // the thrust lock wants a zero first
    // Released mid-air: give it hover thrust at once.
    fly(LegacySetpoint{0, 0, 0, hover_thrust()}, 0.5);
  }
};

// Open loop there is nothing to hold the height (the spin-up leaves it sinking slowly), but
// hover thrust must balance gravity: no acceleration, level, no sideways drift.
TEST_F(PlantTest, HoverThrustBalancesGravityAndStaysLevel) {
  start_hovering();
  const Vector3d p0 = plant.position(), v0 = plant.velocity();
  fly(LegacySetpoint{0, 0, 0, hover_thrust()}, 3.0);
  const auto& f = plant.motor_thrusts();
  // The battery compensation gives the commanded thrust within the sag its filtered voltage
  // has not caught up with.
  EXPECT_NEAR(f[0] + f[1] + f[2] + f[3], body.hover_thrust(), 5e-3 * body.hover_thrust());
  EXPECT_LE(std::abs(plant.velocity()[2]), std::abs(v0[2]) + 0.01) << "it does not accelerate";
  EXPECT_LT((plant.position() - p0).head<2>().norm(), 0.02);
  EXPECT_LT(plant.euler().head<2>().norm(), 0.5 * kDeg);
}

TEST_F(PlantTest, ThrustStaysLockedUntilAZeroThrustSetpoint) {
  plant.reset({0, 0, 2});
  fly(LegacySetpoint{0, 0, 0, 45000}, 0.3);
  EXPECT_TRUE(plant.thrust_locked());
  EXPECT_LT(plant.position()[2], 2.0 - 0.5 * 9.81 * 0.3 * 0.3 + 0.02) << "it falls";
  fly(LegacySetpoint{}, 0.02);
  EXPECT_FALSE(plant.thrust_locked());
}

TEST_F(PlantTest, WireRollRightDipsTheRightSideAndDriftsToMinusY) {
  start_hovering();
  fly(LegacySetpoint{10.0f, 0, 0, hover_thrust()}, 0.6);
  EXPECT_NEAR(plant.euler()[0], 10 * kDeg, 1.5 * kDeg);
  EXPECT_LT(plant.velocity()[1], -0.3);
}

TEST_F(PlantTest, WirePitchIsTheLegacyNoseUpPitchAndDriftsToMinusX) {
  start_hovering();
  fly(LegacySetpoint{0, 10.0f, 0, hover_thrust()}, 0.6);
  EXPECT_NEAR(plant.euler()[1], -10 * kDeg, 1.5 * kDeg) << "right-handed pitch is negative";
  EXPECT_LT(plant.velocity()[0], -0.3);
}

TEST_F(PlantTest, WireYawRateTurnsClockwise) {
  start_hovering();
  fly(LegacySetpoint{0, 0, 90.0f, hover_thrust()}, 1.0);
  EXPECT_LT(plant.euler()[2], -45 * kDeg);
  EXPECT_GT(plant.euler()[2], -110 * kDeg);
}

TEST_F(PlantTest, SilenceLevelsOutAfterHalfASecondAndCutsTheMotorsAfterTwo) {
  start_hovering();
  fly(LegacySetpoint{15.0f, 0, 0, hover_thrust()}, 0.3);
  ASSERT_GT(plant.euler()[0], 8 * kDeg);
  plant.advance_to(plant.time() + 1.0);  // nothing arrives (nor a pose: the gyro holds it)
  EXPECT_LT(std::abs(plant.euler()[0]), 2 * kDeg) << "levelled out";
  EXPECT_FALSE(plant.cut_off());
  plant.advance_to(plant.time() + 1.2);
  EXPECT_TRUE(plant.cut_off());
  fly(LegacySetpoint{}, 0.05);
  fly(LegacySetpoint{0, 0, 0, hover_thrust()}, 0.2);
  for (double d : plant.firmware().duty()) EXPECT_EQ(d, 0.0) << "locked until reboot";
  const auto& f = plant.motor_thrusts();
  EXPECT_LT(f[0] + f[1] + f[2] + f[3], 0.01 * body.hover_thrust()) << "the rotors spin down";
}

// The supervisor's watchdog acts only on a flying vehicle: one that got thrust 0 and then sat
// silent on the floor flies again (supervisor.c: the timeouts apply in the flying states).
TEST_F(PlantTest, ASilentVehicleOnTheFloorIsNotLocked) {
  plant.reset({0, 0, 0});
  fly(LegacySetpoint{}, 0.1);
  plant.advance_to(plant.time() + 5.0);
  EXPECT_FALSE(plant.cut_off());
  fly(LegacySetpoint{0, 0, 0, static_cast<std::uint16_t>(hover_thrust() + 8000)}, 1.0);
  EXPECT_GT(plant.position()[2], 0.05) << "it takes off";
}

// The complementary filter reads the thrust's direction as gravity: held at a commanded tilt,
// the vehicle's estimate drifts towards level and it tilts further than commanded, some
// degrees within a second (docs/protocols/crazyflie.md "Onboard attitude estimate": about 6°
// in 1 s of a dash, with twoKp 0.8). The Kalman filter fed by the pose flies the command.
TEST_F(PlantTest, OnTheComplementaryFilterASustainedTiltOvershootsTheCommand) {
  start_hovering(firmware::Estimator::kComplementary);
  fly(LegacySetpoint{10.0f, 0, 0, hover_thrust()}, 1.0);
  const double drift = plant.euler()[0] / kDeg - 10.0;
  EXPECT_GT(drift, 3.0) << "the estimate was pulled towards level";
  EXPECT_LT(drift, 12.0);

  start_hovering(firmware::Estimator::kKalman);
  fly(LegacySetpoint{10.0f, 0, 0, hover_thrust()}, 1.0);
  EXPECT_NEAR(plant.euler()[0] / kDeg, 10.0, 1.0);
}

// The motors reach 63 % of a thrust step after one time constant: 62.5 ms, the firmware's INDI
// actuator model (Förster's identified poles: 64.7 and 77.5 ms).
TEST_F(PlantTest, MotorsLagAThrustStepByTheIdentifiedTimeConstant) {
  plant.reset({0, 0, 0});
  fly(LegacySetpoint{}, 0.2);
  plant.receive(LegacySetpoint{0, 0, 0, 40000});
  const double start = plant.time();
  plant.advance_to(start + 0.5);
  const auto total = [&] {
    const auto& f = plant.motor_thrusts();
    return f[0] + f[1] + f[2] + f[3];
  };
  const double settled = total();
  plant.reset({0, 0, 0});
  fly(LegacySetpoint{}, 0.2);
  plant.receive(LegacySetpoint{0, 0, 0, 40000});
  plant.advance_to(plant.time() + rotors.time_constant);
  EXPECT_NEAR(total() / settled, 1.0 - std::exp(-1.0), 0.03);
  EXPECT_DOUBLE_EQ(rotors.time_constant, 0.0625);
}

TEST_F(PlantTest, TheFloorHoldsARestingVehicle) {
  plant.reset({0, 0, 0});
  fly(LegacySetpoint{}, 1.0);
  EXPECT_TRUE(plant.on_ground());
  EXPECT_EQ(plant.position()[2], 0.0);
}

}  // namespace
}  // namespace hoop::sim
