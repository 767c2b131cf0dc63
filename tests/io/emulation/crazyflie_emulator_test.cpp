// The packet-level Crazyflie: thrust lock, watchdogs, stops on both protocol branches, params
// by name, log TOC walk and block data, arming, poses, link echo.

#include "io/emulation/crazyflie_emulator.hpp"

#include <gtest/gtest.h>

#include <random>

#include "io/wire/crtp_commander.hpp"
#include "io/wire/crtp_downlink.hpp"
#include "io/wire/crtp_link_bits.hpp"
#include "io/wire/crtp_log.hpp"
#include "io/wire/crtp_param.hpp"
#include "io/wire/crtp_platform.hpp"
#include "io/wire/crtp_supervisor.hpp"

namespace hoop::io {
namespace {

using firmware::LegacySetpoint;
using wire::CrtpPacket;

class EmulatorTest : public ::testing::Test {
 protected:
  // The replies to one packet.
  std::vector<wire::Downlink> send(const CrtpPacket& p, double t) {
    CrazyflieEmulator::Replies out;
    cf.handle(p, t, out);
    return decoded(out);
  }
  std::vector<wire::Downlink> poll(double t) {
    CrazyflieEmulator::Replies out;
    cf.poll(t, out);
    return decoded(out);
  }
  static std::vector<wire::Downlink> decoded(const CrazyflieEmulator::Replies& out) {
    std::vector<wire::Downlink> d;
    for (const CrtpPacket& p : out.packets()) {
      auto r = wire::decode_downlink(p);
      EXPECT_TRUE(r.ok()) << describe(r.error());
      if (r.ok()) d.push_back(*r);
    }
    return d;
  }
  template <class T>
  T only(const std::vector<wire::Downlink>& d) {
    EXPECT_EQ(d.size(), 1u);
    if (d.size() != 1 || !std::holds_alternative<T>(d[0])) {
      ADD_FAILURE() << "not the expected reply";
      return T{};
    }
    return std::get<T>(d[0]);
  }
  void setpoint(float roll, std::uint16_t thrust, double t) {
    EXPECT_TRUE(send(wire::encode_legacy_setpoint({roll, 0, 0, thrust}), t).empty());
  }
  std::uint8_t set_param(std::string_view g, std::string_view n, wire::ParamType type, double v,
                         double t = 0) {
    auto p = wire::encode_param_set_by_name(g, n, type, v);
    EXPECT_TRUE(p.ok());
    const auto r = only<wire::ParamSetReply>(send(*p, t));
    EXPECT_EQ(r.group.view(), g);
    EXPECT_EQ(r.name.view(), n);
    return r.error;
  }

  CrazyflieEmulatorOptions options;
  CrazyflieEmulator cf{options};
};

TEST_F(EmulatorTest, ThrustStaysLockedUntilAZeroThrustSetpoint) {
  setpoint(5, 30000, 0.00);
  EXPECT_TRUE(cf.thrust_locked());
  EXPECT_EQ(cf.setpoint_in_effect(0.00).thrust, 0);
  EXPECT_EQ(cf.setpoint_in_effect(0.00).roll_deg, 5.0f);  // attitude is not locked
  setpoint(0, 0, 0.01);
  EXPECT_FALSE(cf.thrust_locked());
  setpoint(5, 30000, 0.02);
  EXPECT_EQ(cf.setpoint_in_effect(0.02).thrust, 30000);
  EXPECT_EQ(cf.last_setpoint_time(), 0.02);
  // The firmware's cut and clamp.
  setpoint(0, 999, 0.03);
  EXPECT_EQ(cf.setpoint_in_effect(0.03).thrust, 0);
  setpoint(0, 65000, 0.04);
  EXPECT_EQ(cf.setpoint_in_effect(0.04).thrust, 60000);
  EXPECT_EQ(cf.last_legacy_setpoint()->thrust, 65000);
}

TEST_F(EmulatorTest, WatchdogLevelsOutThenCutsAndLocksInFlight) {
  setpoint(0, 0, 0.0);
  setpoint(8, 40000, 0.1);
  EXPECT_EQ(cf.watchdog(0.5), CommanderWatchdog::kActive);
  EXPECT_EQ(cf.setpoint_in_effect(0.5).roll_deg, 8.0f);
  // 500 ms without a setpoint: levelled, thrust kept.
  EXPECT_EQ(cf.watchdog(0.7), CommanderWatchdog::kLevelled);
  EXPECT_EQ(cf.setpoint_in_effect(0.7), (LegacySetpoint{0, 0, 0, 40000}));
  // 2 s: motors cut, and locked because they were running.
  poll(2.2);
  EXPECT_EQ(cf.watchdog(2.2), CommanderWatchdog::kShutdown);
  EXPECT_TRUE(cf.locked());
  EXPECT_EQ(cf.setpoint_in_effect(2.2).thrust, 0);
  setpoint(0, 0, 2.3);
  setpoint(8, 40000, 2.31);
  EXPECT_EQ(cf.setpoint_in_effect(2.31).thrust, 0);  // until reboot
  EXPECT_NE(cf.supervisor_bits(2.31) & wire::kSupervisorBitLocked, 0);
}

TEST_F(EmulatorTest, WatchdogOnTheGroundDoesNotLock) {
  setpoint(0, 0, 0.0);
  poll(3.0);
  EXPECT_EQ(cf.watchdog(3.0), CommanderWatchdog::kShutdown);
  EXPECT_FALSE(cf.locked());
  setpoint(0, 30000, 3.1);
  EXPECT_EQ(cf.setpoint_in_effect(3.1).thrust, 30000);
}

TEST_F(EmulatorTest, GenericStopStopsUntilTheNextSetpoint) {
  setpoint(0, 0, 0.0);
  setpoint(0, 30000, 0.01);
  EXPECT_TRUE(send(wire::encode_stop_setpoint(), 0.02).empty());
  EXPECT_TRUE(cf.stopped());
  EXPECT_EQ(cf.setpoint_in_effect(0.02).thrust, 0);
  EXPECT_EQ(cf.counters().stops, 1u);
  setpoint(0, 30000, 0.03);
  EXPECT_FALSE(cf.stopped());
  EXPECT_EQ(cf.setpoint_in_effect(0.03).thrust, 30000);
}

TEST_F(EmulatorTest, SupervisorEmergencyStopLatches) {
  setpoint(0, 0, 0.0);
  setpoint(0, 30000, 0.01);
  EXPECT_TRUE(send(wire::encode_supervisor_emergency_stop(), 0.02).empty());  // no reply
  EXPECT_TRUE(cf.emergency_stopped());
  setpoint(0, 0, 0.03);
  setpoint(0, 30000, 0.04);
  EXPECT_EQ(cf.setpoint_in_effect(0.04).thrust, 0);
  const auto arm =
      only<wire::SupervisorCommandReply>(send(wire::encode_supervisor_arm(true), 0.05));
  EXPECT_FALSE(arm.success);
}

TEST_F(EmulatorTest, LocalizationEmergencyStopWorksOnEveryVersion) {
  setpoint(0, 0, 0.0);
  setpoint(0, 30000, 0.01);
  send(wire::encode_localization_emergency_stop(), 0.02);
  EXPECT_TRUE(cf.emergency_stopped());
  EXPECT_EQ(cf.setpoint_in_effect(0.02).thrust, 0);
}

TEST(EmulatorProtocol4, HasNoSupervisorButTheLocalizationEmergencyStop) {
  CrazyflieEmulator cf({.protocol_version = 4});
  CrazyflieEmulator::Replies out;
  cf.handle(wire::encode_protocol_version_request(), 0, out);
  ASSERT_EQ(out.size(), 1u);
  auto v = wire::decode_protocol_version(out.packets()[0]);
  ASSERT_TRUE(v.ok());
  EXPECT_EQ(v->version, 4);
  out.clear();
  cf.handle(wire::encode_legacy_setpoint({0, 0, 0, 0}), 0.0, out);
  cf.handle(wire::encode_legacy_setpoint({0, 0, 0, 30000}), 0.01, out);
  cf.handle(wire::encode_supervisor_emergency_stop(), 0.02, out);
  cf.handle(wire::encode_supervisor_arm(true), 0.02, out);
  EXPECT_TRUE(out.empty());  // port 9 goes nowhere
  EXPECT_FALSE(cf.emergency_stopped());
  EXPECT_EQ(cf.setpoint_in_effect(0.02).thrust, 30000);
  cf.handle(wire::encode_localization_emergency_stop(), 0.03, out);
  EXPECT_TRUE(cf.emergency_stopped());
  EXPECT_EQ(cf.setpoint_in_effect(0.03).thrust, 0);
}

TEST(EmulatorUnversioned, DoesNotAnswerTheVersionQuery) {
  CrazyflieEmulator cf({.protocol_version = -1});
  CrazyflieEmulator::Replies out;
  cf.handle(wire::encode_protocol_version_request(), 0, out);
  EXPECT_TRUE(out.empty());
}

TEST_F(EmulatorTest, EmergencyStopWatchdogFiresWhenNotRepeated) {
  send(wire::encode_supervisor_emergency_stop_watchdog(), 0.0);
  send(wire::encode_localization_emergency_stop_watchdog(), 0.9);  // either form feeds it
  poll(1.8);
  EXPECT_FALSE(cf.emergency_stopped());
  poll(1.95);
  EXPECT_TRUE(cf.emergency_stopped());
}

TEST_F(EmulatorTest, ParamsBySetNameWithTheFirmwaresErrnos) {
  EXPECT_EQ(set_param("stabilizer", "estimator", wire::ParamType::kUint8, 2), 0);
  EXPECT_EQ(cf.param("stabilizer", "estimator"), 2.0);
  EXPECT_EQ(set_param("locSrv", "extPosStdDev", wire::ParamType::kFloat, 0.002), 0);
  EXPECT_FLOAT_EQ(static_cast<float>(*cf.param("locSrv", "extPosStdDev")), 0.002f);
  EXPECT_EQ(set_param("stabilizer", "nosuch", wire::ParamType::kUint8, 1),
            wire::crtp_errno::kNoEntry);
  EXPECT_EQ(set_param("stabilizer", "controller", wire::ParamType::kUint16, 1),
            wire::crtp_errno::kInvalid);
  EXPECT_EQ(set_param("firmware", "revision0", wire::ParamType::kUint32, 1),
            wire::crtp_errno::kAccess);
  EXPECT_EQ(cf.param("stabilizer", "controller"), 0.0);
  EXPECT_EQ(cf.params().set_count("stabilizer", "estimator"), 1u);
  // A parameter added for a client (hoopsim serve's thrower).
  ASSERT_TRUE(cf.params().add("hoopsim", "throw", wire::ParamType::kUint8, 0));
  EXPECT_EQ(set_param("hoopsim", "throw", wire::ParamType::kUint8, 1), 0);
  EXPECT_EQ(cf.param("hoopsim", "throw"), 1.0);
  // Unparseable (no NUL after the name): no reply at all, as the firmware.
  CrtpPacket bad;
  bad.header = 0x2F;
  bad.size = 3;
  bad.payload = {0x00, 'a', 0x00};
  EXPECT_TRUE(send(bad, 0).empty());
  EXPECT_EQ(cf.counters().malformed, 1u);
}

TEST_F(EmulatorTest, LogTocHasVbatAfterOtherVariables) {
  const auto info = only<wire::LogTocInfo>(send(wire::encode_log_toc_info_request(), 0));
  EXPECT_EQ(info.count, kEmulatedLogVarCount);
  int vbat = -1;
  for (std::uint16_t id = 0; id < info.count; ++id) {
    const auto item = only<wire::LogTocItem>(send(wire::encode_log_toc_item_request(id), 0));
    ASSERT_TRUE(item.found);
    EXPECT_EQ(item.id, id);
    if (item.group.view() == "pm" && item.name.view() == "vbat") {
      vbat = id;
      EXPECT_EQ(item.type, static_cast<std::uint8_t>(wire::LogType::kFloat));
    }
  }
  EXPECT_GT(vbat, 0);
  EXPECT_FALSE(
      only<wire::LogTocItem>(send(wire::encode_log_toc_item_request(info.count), 0)).found);
}

TEST_F(EmulatorTest, LogBlockSendsItsDataEveryPeriod) {
  const wire::LogVariable vbat{wire::LogType::kFloat, 5};
  auto create = wire::encode_log_create_block(3, std::span(&vbat, 1));
  EXPECT_EQ(only<wire::LogControlReply>(send(*create, 0)), (wire::LogControlReply{6, 3, 0}));
  EXPECT_EQ(only<wire::LogControlReply>(send(*create, 0)).error, wire::crtp_errno::kExists);
  EXPECT_EQ(only<wire::LogControlReply>(send(wire::encode_log_start_block(3, 100), 1.0)).error, 0);
  EXPECT_TRUE(poll(1.05).empty());
  const auto first = only<wire::LogData>(poll(1.10));
  EXPECT_EQ(first.block, 3);
  EXPECT_EQ(first.timestamp_ms, 1100u);
  EXPECT_FLOAT_EQ(static_cast<float>(*wire::log_value(first, 0, wire::LogType::kFloat)), 4.0f);
  cf.set_battery(3.6f);
  // Polled every millisecond for a second: one packet every 100 ms.
  int packets = 0;
  float last = 0;
  for (int ms = 1101; ms <= 2100; ++ms) {
    for (const auto& d : poll(ms * 1e-3)) {
      ++packets;
      last = static_cast<float>(
          *wire::log_value(std::get<wire::LogData>(d), 0, wire::LogType::kFloat));
    }
  }
  EXPECT_EQ(packets, 10);
  EXPECT_FLOAT_EQ(last, 3.6f);
  EXPECT_EQ(only<wire::LogControlReply>(send(wire::encode_log_stop_block(3), 2.1)).error, 0);
  EXPECT_TRUE(poll(3.0).empty());
  EXPECT_EQ(only<wire::LogControlReply>(send(wire::encode_log_reset(), 3.0)).error, 0);
  EXPECT_EQ(cf.log().blocks_in_use(), 0u);
}

TEST_F(EmulatorTest, LogControlErrors) {
  EXPECT_EQ(only<wire::LogControlReply>(send(wire::encode_log_start_block(9, 100), 0)).error,
            wire::crtp_errno::kNoEntry);
  const wire::LogVariable missing{wire::LogType::kFloat, 200};
  EXPECT_EQ(only<wire::LogControlReply>(
                send(*wire::encode_log_create_block(1, std::span(&missing, 1)), 0))
                .error,
            wire::crtp_errno::kNoEntry);
  std::array<wire::LogVariable, 7> floats{};  // 28 bytes of values > 26
  EXPECT_EQ(only<wire::LogControlReply>(send(*wire::encode_log_create_block(2, floats), 0)).error,
            wire::crtp_errno::kTooBig);
  CrtpPacket unknown = wire::encode_log_reset();
  unknown.payload[0] = 0x0F;
  unknown.payload[1] = 0;
  unknown.size = 2;
  EXPECT_EQ(only<wire::LogControlReply>(send(unknown, 0)).error, wire::crtp_errno::kNoExec);
}

TEST(EmulatorArming, MotorsRunOnlyOnceArmed) {
  CrazyflieEmulator cf({.requires_arming = true});
  CrazyflieEmulator::Replies out;
  cf.handle(wire::encode_legacy_setpoint({0, 0, 0, 0}), 0.0, out);
  cf.handle(wire::encode_legacy_setpoint({0, 0, 0, 30000}), 0.01, out);
  EXPECT_FALSE(cf.armed());
  EXPECT_EQ(cf.setpoint_in_effect(0.01).thrust, 0);
  cf.handle(wire::encode_supervisor_arm(true), 0.02, out);
  ASSERT_EQ(out.size(), 1u);
  auto r = wire::decode_supervisor_command_reply(out.packets()[0]);
  ASSERT_TRUE(r.ok());
  EXPECT_TRUE(r->success);
  EXPECT_TRUE(r->state);
  EXPECT_EQ(cf.setpoint_in_effect(0.02).thrust, 30000);
  out.clear();
  cf.handle(wire::encode_supervisor_query(wire::kSupervisorQueryBitfield), 0.02, out);
  auto bits = wire::decode_supervisor_state_reply(out.packets()[0]);
  ASSERT_TRUE(bits.ok());
  EXPECT_EQ(bits->value & (wire::kSupervisorBitArmed | wire::kSupervisorBitFlying |
                           wire::kSupervisorBitAutoArmed),
            wire::kSupervisorBitArmed | wire::kSupervisorBitFlying);
}

TEST_F(EmulatorTest, NotifySetpointStopHandsPriorityBack) {
  setpoint(0, 0, 0.0);
  setpoint(0, 30000, 0.01);
  send(wire::encode_notify_setpoint_stop(100), 0.02);
  EXPECT_EQ(cf.setpoint_in_effect(0.10).thrust, 30000);
  EXPECT_EQ(cf.setpoint_in_effect(0.13).thrust, 0);
  EXPECT_EQ(cf.watchdog(0.13), CommanderWatchdog::kIdle);
  poll(3.0);
  EXPECT_FALSE(cf.locked());  // the high-level commander had the motors
}

TEST_F(EmulatorTest, ExternalPoseAndPosition) {
  send(wire::encode_external_pose({1, 2, 3, 0, 0, 0.6f, 0.8f}), 0);
  ASSERT_TRUE(cf.last_pose().has_value());
  EXPECT_EQ(*cf.last_pose(), (wire::ExternalPose{1, 2, 3, 0, 0, 0.6f, 0.8f}));
  send(wire::encode_external_position({4, 5, 6}), 0);
  EXPECT_EQ(cf.last_pose()->x, 4.0f);
  EXPECT_EQ(cf.last_pose()->qw, 0.8f);
  EXPECT_EQ(cf.counters().poses, 2u);
}

TEST_F(EmulatorTest, LinkEchoSafelinkAndNullPackets) {
  const auto echo = only<wire::LinkEcho>(send(wire::encode_link_echo(0xBEEF), 0));
  EXPECT_EQ(echo.payload.size, 2);
  EXPECT_EQ(echo.payload.bytes[0], 0xEF);
  CrazyflieEmulator::Replies out;
  cf.handle(wire::safelink_request(), 0, out);
  ASSERT_EQ(out.size(), 1u);
  EXPECT_EQ(out.packets()[0], wire::safelink_request());
  EXPECT_TRUE(send(wire::idle_poll_packet(), 0).empty());
}

TEST_F(EmulatorTest, RandomPacketsNeverCrash) {
  std::mt19937 rng(11);
  CrazyflieEmulator::Replies out;
  for (int i = 0; i < 20000; ++i) {
    CrtpPacket p;
    p.header = static_cast<std::uint8_t>(rng());
    p.size = static_cast<std::uint8_t>(rng() % 31);
    for (auto& b : p.payload) b = static_cast<std::uint8_t>(rng() % 4 == 0 ? 0 : rng());
    cf.handle(p, i * 1e-3, out);
    cf.poll(i * 1e-3, out);
    out.clear();
  }
  EXPECT_EQ(cf.counters().packets, 20000u);
}

}  // namespace
}  // namespace hoop::io
