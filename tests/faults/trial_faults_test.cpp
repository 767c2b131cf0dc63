// Faults during a trial (fault_rig.hpp): mocap delayed by 50 ms, duplicated or reordered for
// the whole throw; a one-frame 1 m glitch of the quad in hover; the hoop lost by mocap in
// mid-trial. Each trial is flown to its end and landed; the daemon's record is compared with
// the world's.

#include <gtest/gtest.h>

#include "tests/faults/fault_cases.hpp"
#include "tests/faults/natnet_rewrite.hpp"

namespace {

using namespace hoop::testing;

// The daemon's last trial, as hoopctl --json trial gives it.
hoop::io::Json last_trial(FaultRig& rig) {
  const Output o = rig.daemon().ctl("--json trial");
  const auto reply = hoop::control_socket::parse_reply(o.text.substr(0, o.text.find('\n')));
  return reply ? reply->reply.data : hoop::io::Json{};
}

std::string text(const hoop::io::Json& j, const char* key) {
  const auto* v = hoop::io::find_member(j, key);
  return v && v->is_string() ? v->get<std::string>() : "";
}

struct QualityCase {
  const char* name;
  Faults faults;
  const char* warning;  // what the log must say ("" = nothing expected)
};

// A trial flown through its fault raised none, and, the fault gone, the vehicle lands; the
// records are whole and hold the trial.
FaultRig::Records end_of_one_trial(FaultRig& rig, Verdict& v) {
  EXPECT_EQ(rig.log_since_mark().find("fault:"), std::string::npos) << rig.log_since_mark();
  rig.mocap().clear();
  v = land_after(rig);
  EXPECT_EQ(v.outcome, "landed") << v.to_string();
  const auto records = rig.records();
  EXPECT_TRUE(records.whole);
  EXPECT_EQ(records.trials, 1);
  return records;
}

class MocapQuality : public ::testing::TestWithParam<QualityCase> {};

// The trial is flown and scored; the degradation is said, not silent.
TEST_P(MocapQuality, IsFlownAndSaid) {
  const QualityCase c = GetParam();
  FaultRig rig;
  ASSERT_TRUE(reach(rig, "Hovering")) << rig.daemon().log();
  rig.mark();
  rig.mocap().set(UdpRelay::kDown, c.faults);
  ASSERT_EQ(rig.daemon().ctl("trigger").rc, 0);
  ASSERT_TRUE(rig.daemon().wait_trial()) << rig.daemon().log();
  const hoop::io::Json trial = last_trial(rig);
  const std::string outcome = text(trial, "outcome");
  EXPECT_FALSE(outcome.empty()) << rig.daemon().ctl("trial").text;
  if (*c.warning) {
    EXPECT_TRUE(rig.daemon().wait_log(c.warning)) << rig.log_since_mark();
  }
  Verdict v;
  const auto records = end_of_one_trial(rig, v);
  const auto* err = hoop::io::find_member(trial, "error_cm");
  rig.report(
      std::string("mocap ") + c.name + " in a trial",
      std::string("none: trial ") + outcome +
          (err && err->is_number() ? " " + std::to_string(std::lround(err->get<double>())) + " cm"
                                   : "") +
          (*c.warning ? ", warned" : ""),
      std::nullopt, v, records_text(records));
}

INSTANTIATE_TEST_SUITE_P(
    Faults, MocapQuality,
    ::testing::Values(QualityCase{"delayed_50ms", delayed(0.05), "later than they did at best"},
                      QualityCase{"duplicated", duplicated(), ""},
                      QualityCase{"reordered", reordered(), "arrived out of order"}),
    [](const ::testing::TestParamInfo<QualityCase>& i) { return std::string(i.param.name); });

// One frame with the quad 1 m off: not believed (the outlier gate), no lurch in the world.
TEST(Faults, AOneFrameGlitchOfOneMetreIsNotFlown) {
  FaultRig rig;
  ASSERT_TRUE(reach(rig, "Hovering")) << rig.daemon().log();
  rig.hold(0.0);
  rig.mark();
  const TruthRow before = rig.truth().back();
  rig.mocap().set(UdpRelay::kDown, rewritten(shift_body_once(1, 1.0f)));
  rig.hold(1.5);
  double worst = 0.0;
  for (const TruthRow& r : rig.truth()) {
    if (r.t < rig.mark_t()) continue;
    worst = std::max(worst, std::hypot(r.x - before.x, r.y - before.y, r.z - before.z));
  }
  EXPECT_LT(worst, 0.05) << "the vehicle moved " << worst << " m after the glitch";
  EXPECT_EQ(rig.daemon().state(), "Hovering");
  const Verdict v = land_after(rig);
  EXPECT_EQ(v.outcome, "landed") << v.to_string();
  const auto records = rig.records();
  EXPECT_TRUE(records.whole);
  rig.report("mocap 1 m glitch in hover",
             "outlier gate: not flown (moved " + std::to_string(std::lround(worst * 1000)) + " mm)",
             std::nullopt, v, records_text(records));
}

// The hoop untracked from mid-trial: the last plan is flown to the goal, and the daemon's
// score says the crossing was not seen (unscored) rather than "miss, 0 cm".
TEST(Faults, TheHoopLostInMidTrialIsFlownOnTheLastPlanAndUnscored) {
  FaultRig rig;
  ASSERT_TRUE(reach(rig, "Tracking")) << rig.daemon().log();
  rig.mark();
  rig.mocap().set(UdpRelay::kDown, rewritten(untrack_body(2)));
  ASSERT_TRUE(rig.daemon().wait_trial()) << rig.daemon().log();
  const hoop::io::Json trial = last_trial(rig);
  EXPECT_EQ(text(trial, "outcome"), "unscored") << rig.daemon().ctl("trial").text;
  Verdict v;
  const auto records = end_of_one_trial(rig, v);
  rig.report("hoop lost in mid-trial", "last plan flown; trial " + text(trial, "outcome"),
             std::nullopt, v, records_text(records));
}

}  // namespace
