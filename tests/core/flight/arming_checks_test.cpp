// The arming checks (core/flight/arming_checks.hpp), one test per check: each fails on its
// own fact and passes when the fact is put right, and the order says which is reported first.

#include "core/flight/arming_checks.hpp"
#include "tests/core/flight/arming_fixtures.hpp"

#include <gtest/gtest.h>

#include <array>
#include <cmath>

namespace hoop::flight {
namespace {

using testing::ready;  // facts that pass every check

constexpr ArmingLimits kLimits{3.8, firmware::PowerPath::kLinear120};

TEST(ArmingChecks, FactsThatAreAllRightArm) {
  EXPECT_FALSE(first_failed(ready(), kLimits));
  for (const ArmCheck c : kArmChecks) EXPECT_TRUE(passes(c, ready(), kLimits));
}

// The power path's refusal names the release found and the config's path; the others are
// their fixed text. A short buffer cuts the words rather than overrunning.
TEST(ArmingChecks, APowerPathRefusalNamesTheReleaseAndTheConfig) {
  ArmingFacts f = ready();
  f.vehicle.firmware.release = firmware::Release{2025, 2};
  ASSERT_EQ(first_failed(f, kLimits), ArmCheck::kFirmwarePowerPath);
  std::array<char, 128> words{};
  EXPECT_EQ(word_refusal(ArmCheck::kFirmwarePowerPath, f, kLimits, words),
            "firmware 2025.02 runs battery_scaled; vehicle.power_path says linear_0.120");
  std::array<char, 12> few{};
  EXPECT_EQ(word_refusal(ArmCheck::kFirmwarePowerPath, f, kLimits, few), "firmware 20");
  EXPECT_EQ(word_refusal(ArmCheck::kHoopTracked, f, kLimits, words),
            describe(ArmCheck::kHoopTracked));
}

TEST(ArmingChecks, TheQuadMustBeTracked) {
  ArmingFacts f = ready();
  f.quad_tracked = false;
  EXPECT_EQ(first_failed(f, kLimits), ArmCheck::kQuadTracked);
  EXPECT_EQ(describe(ArmCheck::kQuadTracked), "the quad is not tracked by mocap");
}

TEST(ArmingChecks, TheQuadMustStandOnTheGround) {
  ArmingFacts f = ready();
  f.quad_on_ground = false;
  EXPECT_EQ(first_failed(f, kLimits), ArmCheck::kQuadOnGround);
  EXPECT_NE(describe(ArmCheck::kQuadOnGround).find("taken over and landed"), std::string::npos);
}

TEST(ArmingChecks, TheHoopMustBeTracked) {
  ArmingFacts f = ready();
  f.hoop_tracked = false;
  EXPECT_EQ(first_failed(f, kLimits), ArmCheck::kHoopTracked);
  EXPECT_EQ(describe(ArmCheck::kHoopTracked), "the hoop is not tracked by mocap");
}

TEST(ArmingChecks, TheLinkMustBeUp) {
  ArmingFacts f = ready();
  f.vehicle.link_alive = false;
  EXPECT_EQ(first_failed(f, kLimits), ArmCheck::kLinkUp);
}

TEST(ArmingChecks, TheBatteryMustBeAtLeastArmMinWhenKnown) {
  ArmingFacts f = ready();
  f.vehicle.battery_v = 3.79;
  EXPECT_EQ(first_failed(f, kLimits), ArmCheck::kBatteryCharged);
  f.vehicle.battery_v = 3.8;
  EXPECT_FALSE(first_failed(f, kLimits)) << "at the limit arms";
  f.vehicle.battery_v = NAN;  // a link that reports none (sim://)
  EXPECT_FALSE(first_failed(f, kLimits));
}

TEST(ArmingChecks, AFirmwareQueryStillUnderWayRefuses) {
  ArmingFacts f = ready();
  f.vehicle.firmware.pending = true;
  EXPECT_EQ(first_failed(f, kLimits), ArmCheck::kFirmwareKnown);
}

TEST(ArmingChecks, AReleaseOfAnotherPowerPathRefusesAndNoReleaseTrustsTheConfig) {
  ArmingFacts f = ready();
  f.vehicle.firmware.release = firmware::Release{2025, 2};  // battery-scaled
  EXPECT_EQ(first_failed(f, kLimits), ArmCheck::kFirmwarePowerPath);
  EXPECT_FALSE(first_failed(f, {3.8, firmware::PowerPath::kBatteryScaled}));
  f.vehicle.firmware.release.reset();  // a development build, or no answer
  EXPECT_FALSE(first_failed(f, kLimits));
}

TEST(ArmingChecks, TheFirstFailedCheckIsReportedInOrder) {
  ArmingFacts f = ready();
  f.vehicle.link_alive = false;
  f.hoop_tracked = false;
  EXPECT_EQ(first_failed(f, kLimits), ArmCheck::kHoopTracked);
  for (const ArmCheck c : kArmChecks) EXPECT_FALSE(describe(c).empty());
}

}  // namespace
}  // namespace hoop::flight
