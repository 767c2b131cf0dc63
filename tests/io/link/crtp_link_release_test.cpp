// The CRTP link and the firmware release against the packet-level Crazyflie: the firmware
// version at connect, the battery log's start on releases before 2024.10 (v1, directly or
// after the v2 start's ENOEXEC), and the external-pose stream.

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "io/link/crtp_link.hpp"
#include "io/wire/crtp_localization.hpp"
#include "io/wire/crtp_log.hpp"
#include "tests/io/link/emulated_pipe.hpp"

namespace hoop::io {
namespace {

using testing::EmulatedPipe;
using wire::CrtpPacket;

struct Rig {
  Rig(bool acknowledging, std::string_view version, int blocked_port = -1)
      : cf({.firmware_version = version}),
        pipe(cf, {.acknowledges = acknowledging}),
        link(pipe, testing::test_link_options()) {
    pipe.record = &sent;
    pipe.blocked_port = blocked_port;
  }
  double t() const { return static_cast<double>(ms) * 1e-3; }
  void run_until(double end_s) {
    while (t() < end_s - 1e-9) {
      ++ms;
      pipe.now = t();
      link.service(t());
    }
  }
  // The log starts sent, by command byte (0x03 original, 0x08 v2).
  int log_starts(std::uint8_t command) const {
    int n = 0;
    for (const CrtpPacket& p : sent) {
      n += p.port() == static_cast<std::uint8_t>(wire::CrtpPort::kLog) &&
                   p.channel() == wire::kLogChannelControl && p.size >= 1 && p.payload[0] == command
               ? 1
               : 0;
    }
    return n;
  }
  CrazyflieEmulator cf;
  EmulatedPipe pipe;
  CrtpLink link;
  std::vector<CrtpPacket> sent;
  long ms = 0;
};

class CrtpLinkRelease : public ::testing::TestWithParam<bool> {};
INSTANTIATE_TEST_SUITE_P(Pipes, CrtpLinkRelease, ::testing::Values(true, false),
                         [](const auto& p) { return p.param ? "Acking" : "NotAcking"; });

TEST_P(CrtpLinkRelease, TheFirmwareVersionIsAskedAtConnect) {
  Rig rig(GetParam(), "2025.02");
  EXPECT_EQ(rig.link.status(0).firmware.query, FirmwareQuery::kPending);
  rig.run_until(1.0);
  const FirmwareInfo& f = rig.link.firmware();
  EXPECT_EQ(f.query, FirmwareQuery::kAnswered);
  EXPECT_EQ(f.version(), "2025.02");
  ASSERT_TRUE(f.known_release());
  EXPECT_EQ(*f.known_release(), (firmware::Release{2025, 2}));
  EXPECT_EQ(rig.link.status(1.0).firmware, f);
}

TEST_P(CrtpLinkRelease, AnOldReleaseGetsTheOriginalLogStartDirectly) {
  Rig rig(GetParam(), "2023.11");
  rig.run_until(1.0);
  EXPECT_EQ(rig.link.phase(), CrtpConnectPhase::kReady) << rig.link.diagnostic();
  EXPECT_TRUE(rig.link.stats().battery_logged);
  EXPECT_TRUE(rig.link.stats().log_start_v1);
  EXPECT_EQ(rig.log_starts(wire::kLogControlStartBlockV2), 0);  // known too old: not tried
  EXPECT_GE(rig.log_starts(wire::kLogControlStartBlock), 1);
  EXPECT_NEAR(rig.link.status(1.0).battery_v, 4.0, 1e-6);
}

TEST_P(CrtpLinkRelease, AnUnknownReleaseFallsBackAfterTheV2StartIsRefused) {
  // The firmware version query goes unanswered (the platform port is ignored), so the link
  // tries v2; the 2023.11 vehicle answers ENOEXEC, and the original start follows.
  Rig rig(GetParam(), "2023.11", static_cast<int>(wire::CrtpPort::kPlatform));
  rig.run_until(2.0);
  EXPECT_EQ(rig.link.firmware().query, FirmwareQuery::kNoAnswer);
  EXPECT_EQ(rig.link.phase(), CrtpConnectPhase::kReady) << rig.link.diagnostic();
  EXPECT_GE(rig.log_starts(wire::kLogControlStartBlockV2), 1);
  EXPECT_GE(rig.log_starts(wire::kLogControlStartBlock), 1);
  EXPECT_TRUE(rig.link.stats().log_start_v1);
  EXPECT_NEAR(rig.link.status(2.0).battery_v, 4.0, 1e-6);
  EXPECT_GT(rig.cf.counters().log_data, 5u);  // the block runs: 100 ms period
}

TEST_P(CrtpLinkRelease, ACurrentReleaseUsesTheV2Start) {
  Rig rig(GetParam(), "2026.08");
  rig.run_until(1.0);
  EXPECT_TRUE(rig.link.stats().battery_logged);
  EXPECT_FALSE(rig.link.stats().log_start_v1);
  EXPECT_EQ(rig.log_starts(wire::kLogControlStartBlock), 0);
}

TEST_P(CrtpLinkRelease, PosesGoOutOnceEachAsExternalPoses) {
  Rig rig(GetParam(), "2026.08");
  rig.run_until(1.0);  // connected
  const std::uint64_t before = rig.cf.counters().poses;
  // 100 Hz for 0.5 s, a setpoint stream beside it: every pose arrives.
  for (int i = 0; i < 50; ++i) {
    firmware::ExternalPose p;
    p.position = {0.01 * i, -0.5, 1.25};
    p.attitude = Eigen::Quaterniond(Eigen::AngleAxisd(0.1, Eigen::Vector3d::UnitZ()));
    rig.link.send_pose(rig.t(), p);
    rig.link.send(rig.t(), firmware::LegacySetpoint{});
    rig.run_until(rig.t() + 0.01);
  }
  EXPECT_EQ(rig.cf.counters().poses - before, 50u);
  EXPECT_EQ(rig.link.stats().poses, 50u);
  EXPECT_EQ(rig.link.status(rig.t()).poses, 50u);
  ASSERT_TRUE(rig.cf.last_pose());
  EXPECT_FLOAT_EQ(rig.cf.last_pose()->x, 0.49f);
  EXPECT_FLOAT_EQ(rig.cf.last_pose()->z, 1.25f);
  EXPECT_NEAR(rig.cf.last_pose()->qz, std::sin(0.05), 1e-6);
  EXPECT_NEAR(rig.cf.last_pose()->qw, std::cos(0.05), 1e-6);
  // Nothing given, nothing sent: the link does not repeat the last pose.
  rig.run_until(rig.t() + 0.5);
  EXPECT_EQ(rig.cf.counters().poses - before, 50u);
}

TEST(CrtpLinkReleaseWire, TheOriginalStartCarriesTenMillisecondUnits) {
  const CrtpPacket p = wire::encode_log_start_block_v1(1, 100);
  ASSERT_EQ(p.size, 3);
  EXPECT_EQ(p.payload[0], wire::kLogControlStartBlock);
  EXPECT_EQ(p.payload[2], 10);
  EXPECT_EQ(wire::encode_log_start_block_v1(1, 4).payload[2], 1);        // at least one unit
  EXPECT_EQ(wire::encode_log_start_block_v1(1, 60000).payload[2], 255);  // at most 2.55 s
  const auto req = wire::decode_log_control_request(p);
  ASSERT_TRUE(req);
  EXPECT_EQ(req->period_ms, 100);
}

}  // namespace
}  // namespace hoop::io
