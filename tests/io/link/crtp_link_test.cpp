// The CRTP link against the packet-level Crazyflie through in-memory pipes, acknowledging
// (Crazyradio-like) and not (UDP-like): connect sequence, battery, params, thrust lock,
// setpoint stream, stops on both protocol branches, supervision, quality under loss, reboot,
// trigger parameter, statistics.

#include "io/link/crtp_link.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "io/wire/crtp_commander.hpp"
#include "io/wire/crtp_link_bits.hpp"
#include "io/wire/crtp_localization.hpp"
#include "io/wire/crtp_supervisor.hpp"
#include "tests/io/link/emulated_pipe.hpp"

namespace hoop::io {
namespace {

using firmware::LegacySetpoint;
using testing::EmulatedPipe;
using wire::CrtpPacket;

// A link, its pipe and the vehicle, run in 1 ms steps of daemon time.
struct Rig {
  explicit Rig(bool acknowledging, CrazyflieEmulatorOptions vehicle = {},
               CrtpLinkOptions link_options = testing::test_link_options(),
               EmulatedPipe::Options pipe_options = {})
      : cf(vehicle), pipe(cf, with_ack(pipe_options, acknowledging)), link(pipe, link_options) {
    pipe.record = &sent;
  }
  static EmulatedPipe::Options with_ack(EmulatedPipe::Options o, bool ack) {
    o.acknowledges = ack;
    return o;
  }
  double t() const { return static_cast<double>(ms) * 1e-3; }
  // Runs to `end_s`; while `stream` is set, a setpoint every 10 ms.
  void run_until(double end_s, std::optional<LegacySetpoint> stream = std::nullopt) {
    while (t() < end_s - 1e-9) {
      ++ms;
      pipe.now = t();
      if (stream && ms % 10 == 0) link.send(t(), *stream);
      link.service(t());
    }
  }
  // The legacy setpoints sent since `from` (an index into `sent`).
  std::vector<LegacySetpoint> legacy_sent(std::size_t from = 0) const {
    std::vector<LegacySetpoint> out;
    for (std::size_t i = from; i < sent.size(); ++i) {
      auto s = wire::decode_legacy_setpoint(sent[i]);
      if (s) out.push_back(*s);
    }
    return out;
  }
  std::size_t count_sent(const CrtpPacket& like, std::size_t from = 0) const {
    std::size_t n = 0;
    for (std::size_t i = from; i < sent.size(); ++i) n += sent[i] == like ? 1 : 0;
    return n;
  }

  CrazyflieEmulator cf;
  EmulatedPipe pipe;
  CrtpLink link;
  std::vector<CrtpPacket> sent;
  long ms = 0;
};

class CrtpLinkBothPipes : public ::testing::TestWithParam<bool> {};
INSTANTIATE_TEST_SUITE_P(Pipes, CrtpLinkBothPipes, ::testing::Values(true, false),
                         [](const auto& p) { return p.param ? "Acking" : "NotAcking"; });

TEST_P(CrtpLinkBothPipes, ConnectSequenceCompletesAndBatteryArrives) {
  Rig rig(GetParam(), {.battery_v = 3.9f});
  EXPECT_TRUE(std::isnan(rig.link.status(0).battery_v));
  rig.run_until(1.0);
  EXPECT_EQ(rig.link.phase(), CrtpConnectPhase::kReady) << rig.link.diagnostic();
  EXPECT_EQ(rig.link.protocol_version(), 12);
  EXPECT_EQ(rig.link.diagnostic(), "connected: battery logged");
  EXPECT_TRUE(rig.link.stats().battery_logged);
  EXPECT_EQ(rig.cf.log().blocks_started(), 1u);
  const LinkStatus s = rig.link.status(rig.t());
  EXPECT_TRUE(s.alive);
  EXPECT_FLOAT_EQ(static_cast<float>(s.battery_v), 3.9f);
  EXPECT_GT(s.quality, 0.99);
  EXPECT_EQ(s.received, rig.link.stats().packets_down);
  EXPECT_GT(s.received, 5u) << "connect replies and battery data";
  EXPECT_TRUE(std::isnan(s.rssi_dbm)) << "the in-memory pipe reports no signal strength";
  rig.cf.set_battery(3.6f);
  rig.run_until(1.3);
  const LinkStatus later = rig.link.status(rig.t());
  EXPECT_FLOAT_EQ(static_cast<float>(later.battery_v), 3.6f);
  // Rates over the last full rate window (1 s): the polls or echoes, the battery data.
  EXPECT_GT(later.up_per_s, 50.0);
  EXPECT_GT(later.down_per_s, 5.0);
}

TEST_P(CrtpLinkBothPipes, ParamsAreAppliedAndRefusalsReported) {
  CrtpLinkOptions o = testing::test_link_options();
  ASSERT_TRUE(
      o.add_param(*CrtpParamSetting::make("stabilizer.estimator", wire::ParamType::kUint8, 2)));
  ASSERT_TRUE(o.add_param(
      *CrtpParamSetting::make("locSrv", "extPosStdDev", wire::ParamType::kFloat, 0.002)));
  ASSERT_TRUE(
      o.add_param(*CrtpParamSetting::make("stabilizer", "nosuch", wire::ParamType::kUint8, 1)));
  Rig rig(GetParam(), {}, o);
  rig.run_until(1.0);
  EXPECT_EQ(rig.cf.param("stabilizer", "estimator"), 2.0);
  EXPECT_FLOAT_EQ(static_cast<float>(*rig.cf.param("locSrv", "extPosStdDev")), 0.002f);
  const auto results = rig.link.param_results();
  ASSERT_EQ(results.size(), 3u);
  EXPECT_EQ(results[0], (CrtpParamResult{ParamOutcome::kApplied, 0}));
  EXPECT_EQ(results[1], (CrtpParamResult{ParamOutcome::kApplied, 0}));
  EXPECT_EQ(results[2], (CrtpParamResult{ParamOutcome::kRefused, wire::crtp_errno::kNoEntry}));
  EXPECT_NE(rig.link.diagnostic().find("refused a parameter"), std::string_view::npos);
  EXPECT_EQ(rig.link.phase(), CrtpConnectPhase::kReady);  // the battery still got logged
  EXPECT_FALSE(std::isnan(rig.link.status(rig.t()).battery_v));
}

TEST_P(CrtpLinkBothPipes, FirstSetpointIsThrustZeroThenTheNewestOnce) {
  Rig rig(GetParam());
  rig.run_until(0.5);
  const std::size_t before = rig.sent.size();
  const LegacySetpoint climb{3.0f, -1.0f, 0.0f, 30000};
  // Three setpoints before a service(): only the newest is worth sending.
  rig.link.send(rig.t(), {1, 1, 1, 11111});
  rig.link.send(rig.t(), {2, 2, 2, 22222});
  rig.link.send(rig.t(), climb);
  rig.run_until(0.6);
  const auto legacy = rig.legacy_sent(before);
  ASSERT_EQ(legacy.size(), 2u);
  EXPECT_EQ(legacy[0], LegacySetpoint{});  // thrust 0: releases the lock
  EXPECT_EQ(legacy[1], climb);
  EXPECT_FALSE(rig.cf.thrust_locked());
  EXPECT_EQ(rig.cf.setpoint_in_effect(rig.t()).thrust, 30000);
  // Nothing new: nothing sent in its place.
  rig.run_until(1.5);
  EXPECT_EQ(rig.legacy_sent(before).size(), 2u);
}

TEST_P(CrtpLinkBothPipes, StreamingFromTheStartStillReleasesTheLockFirst) {
  Rig rig(GetParam());
  const LegacySetpoint hover{0, 0, 0, 36000};
  rig.run_until(1.0, hover);
  const auto legacy = rig.legacy_sent();
  ASSERT_GE(legacy.size(), 90u);  // a setpoint every 10 ms, one out each
  EXPECT_EQ(legacy[0].thrust, 0);
  EXPECT_EQ(legacy[1], hover);
  EXPECT_EQ(rig.cf.setpoint_in_effect(rig.t()).thrust, 36000);
  EXPECT_EQ(rig.link.phase(), CrtpConnectPhase::kReady);  // setpoints did not starve it
}

TEST_P(CrtpLinkBothPipes, StopOnProtocol12UsesTheSupervisor) {
  Rig rig(GetParam());
  rig.run_until(0.5, LegacySetpoint{0, 0, 0, 30000});
  ASSERT_EQ(rig.cf.setpoint_in_effect(rig.t()).thrust, 30000);
  const std::size_t before = rig.sent.size();
  rig.link.send(rig.t(), {0, 0, 0, 30000});  // queued, then superseded by the stop
  rig.link.send_stop(rig.t());
  rig.run_until(rig.t() + 0.001);
  ASSERT_GE(rig.sent.size(), before + 2);
  EXPECT_EQ(rig.sent[before], wire::encode_stop_setpoint());
  EXPECT_EQ(rig.sent[before + 1], wire::encode_supervisor_emergency_stop());
  EXPECT_EQ(rig.count_sent(wire::encode_localization_emergency_stop(), before), 0u);
  EXPECT_TRUE(rig.legacy_sent(before).empty());
  EXPECT_TRUE(rig.cf.stopped());
  EXPECT_TRUE(rig.cf.emergency_stopped());
  EXPECT_EQ(rig.cf.setpoint_in_effect(rig.t()).thrust, 0);
  // After a stop, the next setpoint is preceded by a thrust-0 one again.
  const std::size_t after = rig.sent.size();
  rig.link.send(rig.t(), {0, 0, 0, 20000});
  rig.run_until(rig.t() + 0.005);
  const auto legacy = rig.legacy_sent(after);
  ASSERT_EQ(legacy.size(), 2u);
  EXPECT_EQ(legacy[0].thrust, 0);
}

TEST_P(CrtpLinkBothPipes, StopOnProtocol4UsesTheLocalizationPort) {
  Rig rig(GetParam(), {.protocol_version = 4});
  rig.run_until(0.5, LegacySetpoint{0, 0, 0, 30000});
  EXPECT_EQ(rig.link.protocol_version(), 4);
  const std::size_t before = rig.sent.size();
  rig.link.send_stop(rig.t());
  rig.run_until(rig.t() + 0.001);
  EXPECT_EQ(rig.count_sent(wire::encode_stop_setpoint(), before), 1u);
  EXPECT_EQ(rig.count_sent(wire::encode_localization_emergency_stop(), before), 1u);
  EXPECT_EQ(rig.count_sent(wire::encode_supervisor_emergency_stop(), before), 0u);
  EXPECT_TRUE(rig.cf.emergency_stopped());
}

TEST_P(CrtpLinkBothPipes, UnknownProtocolVersionSendsBothEmergencyStops) {
  Rig rig(GetParam(), {.protocol_version = -1});
  rig.run_until(1.5);
  EXPECT_EQ(rig.link.protocol_version(), -1);
  EXPECT_NE(rig.link.diagnostic().find("version unknown"), std::string_view::npos);
  EXPECT_EQ(rig.link.phase(), CrtpConnectPhase::kReady);
  const std::size_t before = rig.sent.size();
  rig.link.send_stop(rig.t());
  rig.run_until(rig.t() + 0.001);
  EXPECT_EQ(rig.count_sent(wire::encode_supervisor_emergency_stop(), before), 1u);
  EXPECT_EQ(rig.count_sent(wire::encode_localization_emergency_stop(), before), 1u);
  EXPECT_TRUE(rig.cf.emergency_stopped());
}

TEST_P(CrtpLinkBothPipes, LinkLostWhenSilentAndAliveWhenBack) {
  Rig rig(GetParam());
  rig.run_until(1.0);
  ASSERT_TRUE(rig.link.status(rig.t()).alive);
  rig.pipe.silent = true;
  rig.run_until(1.2);
  EXPECT_TRUE(rig.link.status(rig.t()).alive);  // within the 0.25 s link-loss time
  rig.run_until(1.3);
  EXPECT_FALSE(rig.link.status(rig.t()).alive);
  EXPECT_GT(rig.link.status(rig.t()).lost, 0u);
  rig.pipe.silent = false;
  rig.run_until(1.35);
  EXPECT_TRUE(rig.link.status(rig.t()).alive);
  // A short outage is a fade, not a reboot: the sequence is not run again.
  EXPECT_EQ(rig.link.phase(), CrtpConnectPhase::kReady);
}

TEST_P(CrtpLinkBothPipes, AfterARebootTheConnectSequenceRunsAgain) {
  CrtpLinkOptions o = testing::test_link_options();
  ASSERT_TRUE(
      o.add_param(*CrtpParamSetting::make("stabilizer.estimator", wire::ParamType::kUint8, 2)));
  Rig rig(GetParam(), {}, o);
  rig.run_until(1.0);
  ASSERT_EQ(rig.cf.param("stabilizer", "estimator"), 2.0);
  rig.pipe.silent = true;
  rig.run_until(2.5);
  CrazyflieEmulator rebooted({.battery_v = 3.5f, .boot_time = 2.5});
  rig.pipe.replace_vehicle(rebooted);
  rig.pipe.silent = false;
  rig.run_until(3.5);
  EXPECT_EQ(rebooted.param("stabilizer", "estimator"), 2.0);
  EXPECT_EQ(rebooted.log().blocks_started(), 1u);
  EXPECT_FLOAT_EQ(static_cast<float>(rig.link.status(rig.t()).battery_v), 3.5f);
}

TEST(CrtpLink, QualityUnder30PercentLossAcking) {
  Rig rig(true, {}, testing::test_link_options(), {.uplink_loss = 0.3, .seed = 3});
  rig.run_until(3.0, LegacySetpoint{0, 0, 0, 30000});
  const LinkStatus s = rig.link.status(rig.t());
  EXPECT_TRUE(s.alive);
  EXPECT_NEAR(s.quality, 0.7, 0.1);
  EXPECT_NEAR(static_cast<double>(s.lost) / static_cast<double>(s.sent), 0.3, 0.05);
  EXPECT_EQ(rig.link.phase(), CrtpConnectPhase::kReady);  // retries carried the sequence
  EXPECT_FALSE(std::isnan(s.battery_v));
  const CrtpLinkStats st = rig.link.stats();
  EXPECT_EQ(st.acks + st.lost, st.packets_up);
  EXPECT_GT(st.retries, 0u);
}

TEST(CrtpLink, QualityUnder30PercentLossNotAcking) {
  // Uplink loss only: the echo's round trip then succeeds 70 % of the time.
  Rig rig(false, {}, testing::test_link_options(), {.uplink_loss = 0.3, .seed = 5});
  rig.run_until(3.0, LegacySetpoint{0, 0, 0, 30000});
  const LinkStatus s = rig.link.status(rig.t());
  EXPECT_TRUE(s.alive);
  EXPECT_NEAR(s.quality, 0.7, 0.12);
  EXPECT_GT(s.lost, 0u);
  EXPECT_EQ(rig.link.phase(), CrtpConnectPhase::kReady);
}

TEST_P(CrtpLinkBothPipes, NoLogAnswerGoesOnWithoutBattery) {
  Rig rig(GetParam());
  rig.pipe.blocked_port = static_cast<int>(wire::CrtpPort::kLog);
  rig.run_until(2.0);
  EXPECT_EQ(rig.link.phase(), CrtpConnectPhase::kReady);
  EXPECT_NE(rig.link.diagnostic().find("battery unknown"), std::string_view::npos)
      << rig.link.diagnostic();
  EXPECT_TRUE(std::isnan(rig.link.status(rig.t()).battery_v));
  EXPECT_TRUE(rig.link.status(rig.t()).alive);
}

TEST(CrtpLink, ABrokenCarrierIsReported) {
  Rig rig(true);
  rig.run_until(0.5);
  rig.pipe.failure = "Crazyradio unplugged";
  rig.run_until(1.0);
  const CrtpLinkStats st = rig.link.stats();
  EXPECT_EQ(st.carrier_error, "Crazyradio unplugged");
  EXPECT_GT(st.send_failures, 0u);
  EXPECT_FALSE(rig.link.status(rig.t()).alive);
}

TEST(CrtpLink, IdlePollsOnlyOnAcknowledgingPipesAndEchoesOnTheOthers) {
  Rig acking(true);
  acking.run_until(1.0);  // (the rates are taken over 1 s from the first service())
  const std::size_t polls = acking.count_sent(wire::idle_poll_packet());
  EXPECT_GT(polls, 400u);  // every 2 ms once the sequence is done
  EXPECT_LE(polls, 500u);
  acking.run_until(1.1);
  EXPECT_NEAR(acking.link.stats().up_per_s, 500, 30);
  EXPECT_NEAR(acking.link.stats().acks_per_s, 500, 30);
  Rig other(false);
  other.run_until(1.0);
  EXPECT_EQ(other.count_sent(wire::idle_poll_packet()), 0u);
  EXPECT_NEAR(static_cast<double>(other.link.stats().polls), 100, 5);  // a link echo every 10 ms
  other.run_until(1.1);
  EXPECT_GT(other.link.stats().down_per_s, 100);  // echoes and the battery block
}

TEST_P(CrtpLinkBothPipes, TriggerParameterIsSet) {
  CrtpLinkOptions o = testing::test_link_options();
  o.trigger_param = *CrtpParamSetting::make("hoopsim.throw", wire::ParamType::kUint8, 1);
  Rig rig(GetParam(), {}, o);
  ASSERT_TRUE(rig.cf.params().add("hoopsim", "throw", wire::ParamType::kUint8, 0));
  rig.run_until(1.0);
  EXPECT_EQ(rig.link.trigger_result().outcome, ParamOutcome::kPending);
  rig.link.notify_trigger(rig.t());
  rig.run_until(1.1);
  EXPECT_EQ(rig.cf.param("hoopsim", "throw"), 1.0);
  EXPECT_EQ(rig.link.trigger_result(), (CrtpParamResult{ParamOutcome::kApplied, 0}));
}

TEST(CrtpLink, TriggerParameterTheVehicleLacksIsRefused) {
  CrtpLinkOptions o = testing::test_link_options();
  o.trigger_param = *CrtpParamSetting::make("hoopsim.throw", wire::ParamType::kUint8, 1);
  Rig rig(true, {}, o);
  rig.run_until(1.0);
  rig.link.notify_trigger(rig.t());
  rig.run_until(1.1);
  EXPECT_EQ(rig.link.trigger_result(),
            (CrtpParamResult{ParamOutcome::kRefused, wire::crtp_errno::kNoEntry}));
}

TEST(CrtpLink, ParamSettingsAreCheckedWhenMade) {
  EXPECT_FALSE(CrtpParamSetting::make("nodot", wire::ParamType::kUint8, 1).ok());
  EXPECT_FALSE(CrtpParamSetting::make("a.b.c", wire::ParamType::kUint8, 1).ok());
  EXPECT_FALSE(CrtpParamSetting::make("g.n", wire::ParamType::kUint8, 300).ok());
  auto long_name =
      CrtpParamSetting::make("abcdefghijklmno", "abcdefghijklmno", wire::ParamType::kUint8, 1);
  ASSERT_FALSE(long_name.ok());
  EXPECT_NE(long_name.error().message.find("30"), std::string::npos);
  CrtpLinkOptions o = testing::test_link_options();
  for (std::size_t i = 0; i < CrtpLinkOptions::kMaxParams; ++i) {
    EXPECT_TRUE(o.add_param(*CrtpParamSetting::make("g.n", wire::ParamType::kUint8, 1)));
  }
  EXPECT_FALSE(o.add_param(*CrtpParamSetting::make("g.n", wire::ParamType::kUint8, 1)));
}

TEST(CrtpLink, InvalidOptionsAreRefused) {
  CrazyflieEmulator cf;
  EmulatedPipe pipe(cf, {});
  CrtpLinkOptions o = testing::test_link_options();
  o.quality_window = 0;
  EXPECT_THROW(CrtpLink(pipe, o), std::invalid_argument);
  o = testing::test_link_options();
  o.link_loss_s = 0;
  EXPECT_THROW(CrtpLink(pipe, o), std::invalid_argument);
  // No link loss of its own: one the config did not fill is refused, naming it.
  try {
    CrtpLink unset(pipe, CrtpLinkOptions{});
    ADD_FAILURE() << "a link built on an unset link loss";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("link_loss_s = nan"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace hoop::io
