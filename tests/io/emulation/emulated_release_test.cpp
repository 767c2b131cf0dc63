// The emulated Crazyflie's release: the firmware version it reports, the log start v2 that
// releases before 2024.10 refuse with ENOEXEC (log.c of 2023.11 has no such command) while the
// original start works on every one, and the estimator parameter a ground station sets.

#include <gtest/gtest.h>

#include <optional>

#include "io/emulation/crazyflie_emulator.hpp"
#include "io/wire/crtp_commander.hpp"
#include "io/wire/crtp_downlink.hpp"
#include "io/wire/crtp_localization.hpp"
#include "io/wire/crtp_log.hpp"
#include "io/wire/crtp_param.hpp"
#include "io/wire/crtp_platform.hpp"

namespace hoop::io {
namespace {

std::optional<wire::Downlink> one_reply(CrazyflieEmulator& cf, const wire::CrtpPacket& p,
                                        double t) {
  CrazyflieEmulator::Replies out;
  cf.handle(p, t, out);
  if (out.size() != 1) return std::nullopt;
  auto d = wire::decode_downlink(out.packets()[0]);
  if (!d) return std::nullopt;
  return *d;
}

std::string reported_version(CrazyflieEmulator& cf) {
  const auto r = one_reply(cf, wire::encode_firmware_version_request(), 0);
  if (!r || !std::holds_alternative<wire::PlatformFirmwareVersion>(*r)) return "<none>";
  return std::string(std::get<wire::PlatformFirmwareVersion>(*r).tag.view());
}

// The errno of a log control request's reply; -1 without one.
int log_errno(CrazyflieEmulator& cf, const wire::CrtpPacket& p, double t) {
  const auto r = one_reply(cf, p, t);
  if (!r || !std::holds_alternative<wire::LogControlReply>(*r)) return -1;
  return std::get<wire::LogControlReply>(*r).error;
}

// A block 1 with pm.vbat, created.
void create_vbat_block(CrazyflieEmulator& cf) {
  const wire::LogVariable vbat{wire::LogType::kFloat,
                               static_cast<std::uint16_t>(EmulatedLogVar::kVbat)};
  ASSERT_EQ(log_errno(cf, *wire::encode_log_create_block(1, std::span(&vbat, 1)), 0), 0);
}

TEST(EmulatedRelease, ReportsTheConfiguredVersion) {
  CrazyflieEmulator current;
  EXPECT_EQ(reported_version(current), "2026.08");
  EXPECT_EQ(current.firmware_version(), CrazyflieEmulatorOptions::kDefaultFirmwareVersion);
  std::string text = "2025.02";
  CrazyflieEmulator old({.firmware_version = text});
  text = "overwritten";  // the emulator keeps its own copy
  EXPECT_EQ(reported_version(old), "2025.02");
}

TEST(EmulatedRelease, BeforeOctober2024TheV2StartIsUnknown) {
  CrazyflieEmulator cf({.firmware_version = "2023.11"});
  create_vbat_block(cf);
  EXPECT_EQ(log_errno(cf, wire::encode_log_start_block(1, 100), 0.0), wire::crtp_errno::kNoExec);
  EXPECT_EQ(cf.log().blocks_started(), 0u);
  EXPECT_EQ(log_errno(cf, wire::encode_log_start_block_v1(1, 100), 0.0), 0);
  EXPECT_EQ(cf.log().blocks_started(), 1u);
  // 100 ms in 10 ms units: one data packet per 100 ms.
  int data = 0;
  for (int ms = 1; ms <= 1000; ++ms) {
    CrazyflieEmulator::Replies out;
    cf.poll(ms * 1e-3, out);
    data += static_cast<int>(out.size());
  }
  EXPECT_EQ(data, 10);
}

TEST(EmulatedRelease, FromOctober2024BothStartsWork) {
  for (const char* version : {"2024.10", "2026.08", "dev-build"}) {
    CrazyflieEmulator cf({.firmware_version = version});
    create_vbat_block(cf);
    EXPECT_EQ(log_errno(cf, wire::encode_log_start_block(1, 100), 0.0), 0) << version;
    EXPECT_EQ(log_errno(cf, wire::encode_log_stop_block(1), 0.0), 0);
    EXPECT_EQ(log_errno(cf, wire::encode_log_start_block_v1(1, 100), 0.0), 0) << version;
  }
}

TEST(EmulatedRelease, TheEstimatorParameterIsRecorded) {
  CrazyflieEmulator cf;
  EXPECT_EQ(cf.params().estimator(), 0);
  const auto p =
      wire::encode_param_set_by_name("stabilizer", "estimator", wire::ParamType::kUint8, 2);
  ASSERT_TRUE(p);
  const auto r = one_reply(cf, *p, 0);
  ASSERT_TRUE(r && std::holds_alternative<wire::ParamSetReply>(*r));
  EXPECT_EQ(std::get<wire::ParamSetReply>(*r).error, 0);
  EXPECT_EQ(cf.params().estimator(), 2);
}

}  // namespace
}  // namespace hoop::io

namespace hoop::io {
namespace {

// Attached to a vehicle's firmware (hoopsim serve), the emulator is that firmware's CRTP face:
// the estimator parameter switches the vehicle's estimator, a streamed pose reaches its Kalman
// filter, a setpoint its commander, and the battery it logs is the vehicle's.
// With no vehicle, its own firmware runs the release it reports: power path and all.
TEST(EmulatorOnAVehicle, ItsOwnFirmwareRunsTheReportedRelease) {
  CrazyflieEmulatorOptions old;
  old.firmware_version = "2025.02";
  EXPECT_EQ(CrazyflieEmulator(old).vehicle().power_path(), firmware::PowerPath::kBatteryScaled);
  EXPECT_EQ(CrazyflieEmulator().vehicle().power_path(), firmware::PowerPath::kLinear120);
}

TEST(EmulatorOnAVehicle, PacketsReachTheVehiclesOwnFirmware) {
  firmware::CrazyflieFirmware vehicle;
  CrazyflieEmulator cf({}, &vehicle);
  CrazyflieEmulator::Replies out;
  ASSERT_EQ(vehicle.estimator(), firmware::Estimator::kComplementary);
  const auto set =
      wire::encode_param_set_by_name("stabilizer", "estimator", wire::ParamType::kUint8, 2);
  ASSERT_TRUE(set.ok());
  cf.handle(*set, 0.0, out);
  EXPECT_EQ(vehicle.estimator(), firmware::Estimator::kKalman);

  const Eigen::Quaterniond rolled(Eigen::AngleAxisd(0.1, Eigen::Vector3d::UnitX()));
  for (int i = 0; i < 30; ++i) {
    const double t = 0.01 * i;
    vehicle.tick(t, Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitZ(), 4.0);
    cf.handle(wire::encode_external_pose(
                  {0, 0, 1, static_cast<float>(rolled.x()), 0, 0, static_cast<float>(rolled.w())}),
              t, out);
  }
  EXPECT_LT(vehicle.attitude_estimate().angularDistance(rolled), 0.01);

  cf.handle(wire::encode_legacy_setpoint({0, 0, 0, 0}), 0.3, out);
  cf.handle(wire::encode_legacy_setpoint({0, 0, 0, 30000}), 0.31, out);
  EXPECT_EQ(vehicle.commander().in_effect(0.31).thrust, 30000);
  EXPECT_FLOAT_EQ(cf.battery(), 4.0f);
}

}  // namespace
}  // namespace hoop::io
