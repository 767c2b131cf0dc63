// The power path by release against the figures of the firmware's own code
// (motors.c, stabilizer.c, platform_defaults_cf2.h of the releases named).

#include "core/firmware/power_distribution.hpp"

#include <gtest/gtest.h>

#include "core/firmware/thrust_map.hpp"

namespace hoop::firmware {
namespace {

std::array<double, 4> all(double m) {
  return {m, m, m, m};
}

// Ticks enough for the 1 kHz voltage filter (b = 0.01) to settle on `volts`.
std::array<double, 4> settled(PowerDistribution& p, double command, double volts) {
  std::array<double, 4> d{};
  for (int i = 0; i < 2000; ++i) d = p.duty(all(command), volts);
  return d;
}

TEST(PowerPath, ReleasesMapToTheirPaths) {
  EXPECT_EQ(power_path_of({2015, 1}), PowerPath::kRawDuty);
  EXPECT_EQ(power_path_of({2015, 8}), PowerPath::kBatteryScaled);
  EXPECT_EQ(power_path_of({2025, 2}), PowerPath::kBatteryScaled);
  EXPECT_EQ(power_path_of({2025, 9}), PowerPath::kLinear1125);
  EXPECT_EQ(power_path_of({2025, 12}), PowerPath::kLinear1125);
  EXPECT_EQ(power_path_of({2026, 4}), PowerPath::kLinear120);
  EXPECT_EQ(power_path_of({2026, 8}), PowerPath::kLinear120);
  EXPECT_FALSE(has_log_start_v2({2024, 2}));
  EXPECT_TRUE(has_log_start_v2({2024, 10}));
}

TEST(PowerPath, VersionStringsParseToTheirRelease) {
  EXPECT_EQ(parse_release("2026.08"), (Release{2026, 8}));
  EXPECT_EQ(parse_release("2024.10.2 +12"), (Release{2024, 10}));
  EXPECT_EQ(parse_release("2025.02+emulated"), (Release{2025, 2}));
  EXPECT_EQ(parse_release("2024.10-rc1"), (Release{2024, 10}));
  EXPECT_EQ(parse_release("2015.1"), (Release{2015, 1}));
  EXPECT_FALSE(parse_release(""));
  EXPECT_FALSE(parse_release("dirty"));
  EXPECT_FALSE(parse_release("2026.13"));
  EXPECT_FALSE(parse_release("2026.081"));
  EXPECT_FALSE(parse_release("26.08"));
  for (PowerPath p : {PowerPath::kRawDuty, PowerPath::kBatteryScaled, PowerPath::kLinear1125,
                      PowerPath::kLinear120}) {
    EXPECT_EQ(parse_power_path(power_path_name(p)), p);
    EXPECT_EQ(power_path_of(newest_release_with(p)), p);
  }
}

// One release is modelled; its name and its value, and the newest of the current power path, are
// the same release.
TEST(PowerPath, TheModelledReleaseIsOneRelease) {
  EXPECT_EQ(parse_release(kModelledReleaseName), kModelledRelease);
  EXPECT_EQ(to_string(kModelledRelease), kModelledReleaseName);
  EXPECT_EQ(newest_release_with(power_path_of(kModelledRelease)), kModelledRelease);
}

// 2026.08: command / 65535 × 0.120 N per motor, whatever the battery: the duty that gives it is
// the inverse of the firmware's voltage fit over the (filtered) battery voltage.
TEST(PowerPath, LinearThrustIsTheCommandsShareOfTheFullScaleAtAnyBattery) {
  const double hover_command = 42900;  // a 32 g vehicle: 0.0785 N per motor
  for (double volts : {4.1, 3.8, 3.5}) {
    PowerDistribution p(PowerPath::kLinear120);
    const auto d = settled(p, hover_command, volts);
    const double thrust = thrust_from_voltage(d[0] / 65535.0 * volts);
    EXPECT_NEAR(thrust, 0.120 * hover_command / 65535.0, 1e-5) << volts << " V";
  }
  const firmware::ThrustMap nominal(PowerPath::kLinear120, {});
  EXPECT_NEAR(nominal.command(0.032 * 9.81 / 4), hover_command, 100);
  // At the legacy cap of 60000: 0.110 N per motor, 0.439 N in all.
  EXPECT_NEAR(nominal.collective_max(), 0.4395, 1e-3);
}

// A request below THRUST_MIN (0.0128 N on 2026.08, 0.02 N on 2025.09) turns the motor off.
TEST(PowerPath, TheLinearPathsHaveADeadZone) {
  PowerDistribution p120(PowerPath::kLinear120);
  EXPECT_EQ(settled(p120, 6900, 3.9)[0], 0.0);
  EXPECT_GT(settled(p120, 7100, 3.9)[0], 0.0);
  PowerDistribution p1125(PowerPath::kLinear1125);
  EXPECT_EQ(settled(p1125, 11600, 3.9)[0], 0.0);
  EXPECT_GT(settled(p1125, 11700, 3.9)[0], 0.0);
  const firmware::ThrustMap nominal(PowerPath::kLinear120, {});
  EXPECT_EQ(nominal.thrust(6900), 0.0);
  EXPECT_EQ(nominal.command(0.01), 0.0);
}

// The cap comes after the compensation: on a flat battery the highest motor's excess over
// 65535 is taken off all four (powerDistributionCap), so the roll differential survives.
TEST(PowerPath, TheCapAfterCompensationKeepsTheDifferential) {
  PowerDistribution p(PowerPath::kLinear120);
  for (int i = 0; i < 2000; ++i) p.duty(all(60000), 3.0);
  const auto d = p.duty({62000, 58000, 62000, 58000}, 3.0);
  EXPECT_DOUBLE_EQ(d[0], 65535.0);
  EXPECT_GT(d[0] - d[1], 1500.0) << "not clipped flat";
}

// 2025.02: the command as grams (60 g full scale), volts = -0.0006239 t² + 0.088 t, over the
// unfiltered battery voltage.
TEST(PowerPath, BatteryScaledDividesTheFitsVoltsByTheBattery) {
  PowerDistribution p(PowerPath::kBatteryScaled);
  const double grams = 40000 / 65536.0 * 60.0;
  const double volts = -0.0006239 * grams * grams + 0.088 * grams;
  EXPECT_NEAR(p.duty(all(40000), 4.0)[0], 65535 * volts / 4.0, 1e-6);
  EXPECT_NEAR(p.duty(all(40000), 3.5)[0], 65535 * volts / 3.5, 1e-6);
}

// Before 2022.12 each motor was clamped on its own, before the compensation.
TEST(PowerPath, BeforeTheCapReworkEachMotorWasClampedAlone) {
  PowerDistribution p(PowerPath::kRawDuty, false);
  const auto d = p.duty({70000, 60000, 60000, -100}, 3.7);
  EXPECT_EQ(d[0], 65535);
  EXPECT_EQ(d[1], 60000) << "no reduction shared with the others";
  EXPECT_EQ(d[3], 0);
}

TEST(PowerPath, RawDutyIsTheCommandCappedAt65535) {
  PowerDistribution p(PowerPath::kRawDuty);
  EXPECT_EQ(p.duty(all(40000), 3.7)[0], 40000);
  const auto d = p.duty({70000, 60000, 60000, 60000}, 3.7);
  EXPECT_EQ(d[0], 65535);
  EXPECT_EQ(d[1], 55535);
}

TEST(PowerPath, TheVoltageFitInvertsOverTheFlyingRange) {
  for (double f = 0.0; f <= 0.2; f += 0.01) {
    EXPECT_NEAR(thrust_from_voltage(voltage_for_thrust(f)), f, 1e-9) << f;
  }
}

}  // namespace
}  // namespace hoop::firmware

namespace hoop::firmware {
namespace {

// motors.c below 2 V: 2025.02 passes the command uncompensated, 2025.09 and later give 0.
TEST(PowerPath, BelowTwoVoltsTheReleasesDiffer) {
  PowerDistribution scaled(PowerPath::kBatteryScaled);
  EXPECT_EQ(scaled.duty(all(40000), 1.5)[0], 40000);
  PowerDistribution linear(PowerPath::kLinear120);
  EXPECT_EQ(settled(linear, 40000, 1.5)[0], 0.0);
}

}  // namespace
}  // namespace hoop::firmware
