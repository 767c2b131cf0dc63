// Mocap faults against hoopd in flight (fault_rig.hpp): the quad's and the hoop's frames cut
// for 0.1 s (ridden out: the stale limit is 0.25 s, docs/failsafes.md), for 0.5 s (the blind
// descent, then a guided landing once frames return) and for good (the blind descent to the
// floor, motors stopped), in every flying state including Landing.

#include <gtest/gtest.h>

#include "tests/faults/fault_cases.hpp"

namespace {

using namespace hoop::testing;

struct MocapCut {
  const char* state;
  double seconds;  // < 0: for good
};

std::string name(const MocapCut& c) {
  return std::string(c.state) + (c.seconds < 0     ? "_ForGood"
                                 : c.seconds < 0.3 ? "_100ms"
                                                   : "_500ms");
}

class MocapCutIn : public ::testing::TestWithParam<MocapCut> {};

TEST_P(MocapCutIn, LeavesTheVehicleSafe) {
  const MocapCut c = GetParam();
  FaultRig rig;
  ASSERT_TRUE(reach(rig, c.state)) << rig.daemon().log();
  rig.mark();
  rig.mocap().set(UdpRelay::kDown, cut());
  if (c.seconds > 0) {
    rig.hold(c.seconds);
    rig.mocap().clear();
  }
  const bool ridden_out = c.seconds > 0 && c.seconds < 0.25;
  std::string failsafe = "none (ridden out)";
  std::optional<double> latency;
  Verdict v;
  if (ridden_out) {
    rig.hold(1.0);
    EXPECT_EQ(rig.log_since_mark().find("BlindDescent"), std::string::npos)
        << "0.1 s without frames is inside the stale limit\n"
        << rig.log_since_mark();
    v = land_after(rig);
    EXPECT_EQ(v.outcome, "landed") << v.to_string() << "\n" << rig.log_since_mark();
  } else {
    ASSERT_TRUE(rig.daemon().wait_log("-> BlindDescent")) << rig.daemon().log();
    latency = rig.latency_ms("-> BlindDescent");
    ASSERT_TRUE(latency) << rig.log_since_mark();
    EXPECT_GE(*latency, 200.0) << "not before the stale limit (0.25 s)";
    EXPECT_LE(*latency, 1000.0);
    if (c.seconds > 0) {
      failsafe = "blind descent, then landing on regained mocap";
      EXPECT_TRUE(rig.daemon().wait_log("BlindDescent -> Landing")) << rig.log_since_mark();
      rig.wait_settled(30.0);
      v = rig.verdict();
      EXPECT_TRUE(v.outcome == "landed" || v.outcome == "descended") << v.to_string();
    } else {
      failsafe = "blind descent to the floor, motors stopped";
      EXPECT_TRUE(rig.daemon().wait_log("BlindDescent -> Emergency")) << rig.log_since_mark();
      rig.wait_settled(30.0);
      v = rig.verdict();
      EXPECT_TRUE(v.outcome == "descended" || v.outcome == "landed") << v.to_string();
    }
  }
  EXPECT_NE(v.outcome, "flew away");
  EXPECT_NE(v.outcome, "fell");
  const auto records = rig.records();
  EXPECT_GE(records.files, 1);
  EXPECT_TRUE(records.whole);
  rig.report("mocap cut " + name(c), failsafe, latency, v, records_text(records));
}

INSTANTIATE_TEST_SUITE_P(Faults, MocapCutIn,
                         ::testing::Values(MocapCut{"TakingOff", 0.1}, MocapCut{"TakingOff", 0.5},
                                           MocapCut{"TakingOff", -1}, MocapCut{"Hovering", 0.1},
                                           MocapCut{"Hovering", 0.5}, MocapCut{"Hovering", -1},
                                           MocapCut{"WaitingForThrow", 0.1},
                                           MocapCut{"WaitingForThrow", 0.5},
                                           MocapCut{"WaitingForThrow", -1},
                                           MocapCut{"Tracking", 0.1}, MocapCut{"Tracking", 0.5},
                                           MocapCut{"Tracking", -1}, MocapCut{"Committed", 0.1},
                                           MocapCut{"Committed", 0.5}, MocapCut{"Committed", -1},
                                           MocapCut{"GoalHover", 0.1}, MocapCut{"GoalHover", 0.5},
                                           MocapCut{"GoalHover", -1}, MocapCut{"Landing", 0.1},
                                           MocapCut{"Landing", 0.5}, MocapCut{"Landing", -1}),
                         [](const ::testing::TestParamInfo<MocapCut>& i) { return name(i.param); });

}  // namespace
