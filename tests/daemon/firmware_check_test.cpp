// The vehicle's firmware release at arming (core/flight/arming_checks.hpp, worded by its
// word_refusal) against the packet-level Crazyflie, and the external-pose stream through the
// runtime's ingest and radio threads (core/flight/pose_stream.hpp).

#include <gtest/gtest.h>

#include <array>

#include "io/link/crtp_link.hpp"
#include "tests/daemon/runtime_rig.hpp"
#include "tests/daemon/shipped_runtime.hpp"
#include "tests/io/link/emulated_pipe.hpp"

namespace hoop::daemon {
namespace {

using testing::FakeLink;
using testing::frame;
using testing::Rig;

// A CRTP link to an emulated Crazyflie reporting `version`, connected for 1 s of 1 ms steps.
io::LinkStatus connected_to(std::string_view version) {
  io::CrazyflieEmulator cf({.firmware_version = version});
  io::testing::EmulatedPipe pipe(cf, {});
  io::CrtpLink link(pipe, io::testing::test_link_options());
  for (int ms = 1; ms <= 1000; ++ms) {
    pipe.now = ms * 1e-3;
    link.service(pipe.now);
  }
  return link.status(1.0);
}

// Whether the firmware the link found passes arming, every other fact being right; a refusal
// must be a firmware check's.
bool arms(const io::LinkStatus& link, firmware::PowerPath configured) {
  io::LinkStatus up = link;
  up.alive = true;
  const flight::ArmingFacts facts{true, true, true, io::vehicle_health(up)};
  const auto failed = flight::first_failed(facts, {3.8, configured});
  EXPECT_TRUE(!failed || *failed == flight::ArmCheck::kFirmwareKnown ||
              *failed == flight::ArmCheck::kFirmwarePowerPath)
      << "refused by " << flight::describe(*failed);
  return !failed;
}

TEST(FirmwareCheck, AReleaseOfAnotherPowerPathIsRefusedByName) {
  const io::LinkStatus old = connected_to("2025.02");
  ASSERT_EQ(old.firmware.query, io::FirmwareQuery::kAnswered);
  EXPECT_EQ(old.firmware.version(), "2025.02");
  EXPECT_FALSE(arms(old, firmware::PowerPath::kLinear120));
  std::array<char, 128> words{};
  const flight::ArmingFacts old_facts{true, true, true, io::vehicle_health(old)};
  EXPECT_EQ(flight::word_refusal(flight::ArmCheck::kFirmwarePowerPath, old_facts,
                                 {3.8, firmware::PowerPath::kLinear120}, words),
            "firmware 2025.02 runs battery_scaled; vehicle.power_path says linear_0.120");
  // The config that says what that release does arms.
  EXPECT_TRUE(arms(old, firmware::PowerPath::kBatteryScaled));

  const io::LinkStatus current = connected_to("2026.08");
  EXPECT_EQ(current.firmware.version(), "2026.08");
  EXPECT_TRUE(arms(current, firmware::PowerPath::kLinear120));
}

TEST(FirmwareCheck, UnknownReleasesArmButAPendingQueryDoesNot) {
  // A development build names no release: the config's power path is trusted.
  const io::LinkStatus dev = connected_to("dirty-3f2a1c");
  EXPECT_EQ(dev.firmware.query, io::FirmwareQuery::kAnswered);
  EXPECT_FALSE(dev.firmware.known_release());
  EXPECT_TRUE(arms(dev, firmware::PowerPath::kLinear120));
  std::array<char, 128> words{};
  const flight::ArmingFacts dev_facts{true, true, true, io::vehicle_health(dev)};
  EXPECT_EQ(flight::word_refusal(flight::ArmCheck::kFirmwarePowerPath, dev_facts,
                                 {3.8, firmware::PowerPath::kLinear120}, words),
            flight::describe(flight::ArmCheck::kFirmwarePowerPath))
      << "no release to name";

  io::LinkStatus silent;
  silent.firmware.query = io::FirmwareQuery::kNoAnswer;
  EXPECT_TRUE(arms(silent, firmware::PowerPath::kLinear120));
  io::LinkStatus asking = silent;
  asking.firmware.query = io::FirmwareQuery::kPending;
  EXPECT_FALSE(arms(asking, firmware::PowerPath::kLinear120));
  // Links without firmware (sim://) are not checked.
  io::LinkStatus none;
  EXPECT_TRUE(arms(none, firmware::PowerPath::kLinear120));
}

TEST(FirmwareCheck, TheRuntimeRefusesToArmWithTheReleaseInTheReason) {
  for (const char* version : {"2025.02", "2026.08"}) {
    FakeLink link;
    link.firmware = connected_to(version).firmware;
    Rig rig(link);
    double t = 0.0;
    rig.feed({frame(0.0, {-1, 0, 0}), frame(0.005, {-1, 0, 0})});
    rig.tick(t += 0.01);
    const CommandAck arm = rig.command(trial::Event::kArm, t);
    if (std::string_view(version) == "2025.02") {
      EXPECT_FALSE(arm.ok);
      EXPECT_EQ(arm.reason,
                "firmware 2025.02 runs battery_scaled; vehicle.power_path says linear_0.120");
    } else {
      EXPECT_TRUE(arm.ok) << arm.reason;
    }
  }
}

TEST(FirmwareCheck, PosesGoToTheLinkPerFrameAndStopWhenMocapStops) {
  FakeLink link;
  Rig rig(link);
  double t = 0.0;
  for (int i = 0; i < 50; ++i) {  // 100 Hz mocap, one frame per tick
    rig.feed({frame(t, {-1.0 + 0.001 * i, 0, 0})});
    rig.tick(t += 0.01);
  }
  EXPECT_EQ(link.poses.size(), 50u);
  for (std::size_t i = 1; i < link.poses.size(); ++i) {
    EXPECT_GT(link.poses[i].x, link.poses[i - 1].x) << "each pose a new frame's";
  }
  const std::size_t before = link.poses.size();
  for (int i = 0; i < 50; ++i) rig.tick(t += 0.01);  // mocap lost: frames stop
  EXPECT_EQ(link.poses.size(), before);
  // A frame that lost the quad sends nothing either.
  flight::MocapFrame lost = frame(t, {0, 0, 0});
  lost.quad.valid = false;
  rig.feed({lost});
  rig.tick(t += 0.01);
  EXPECT_EQ(link.poses.size(), before);
}

TEST(FirmwareCheck, PosesKeepTheConfiguredRate) {
  FakeLink link;
  RuntimeLimits limits = hoop::testing::shipped_limits();
  limits.pose_stream.rate_hz = 50.0;
  Rig rig(link, limits);
  double t = 0.0;
  for (int i = 0; i < 100; ++i) {  // 1 s of 100 Hz mocap
    rig.feed({frame(t, {-1, 0, 0})});
    rig.tick(t += 0.01);
  }
  EXPECT_NEAR(static_cast<double>(link.poses.size()), 50.0, 1.0);
}

}  // namespace
}  // namespace hoop::daemon
