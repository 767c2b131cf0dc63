// Radio-link faults against hoopd in hover (fault_rig.hpp): CRTP datagrams lost at random both
// ways at 10, 30 and 60 %, blackouts of 0.3 s and 1 s, and a permanent cut. The link-loss
// limit is 0.25 s without an ack (docs/failsafes.md); past it hoopd lands, and once nothing
// reaches the vehicle, only its own firmware can act (levels out at 0.5 s, stops at 2 s).

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "tests/faults/fault_cases.hpp"

namespace {

using namespace hoop::testing;

// Random loss: at 10 and 30 % the link is ridden out; at 60 % either ridden out or landed on
// a link fault (the loss is random: a 0.25 s run of failures both ways is possible). Either
// way the vehicle is under control and lands.
class LinkLoss : public ::testing::TestWithParam<double> {};

TEST_P(LinkLoss, IsRiddenOutOrLanded) {
  const double p = GetParam();
  FaultRig rig;
  ASSERT_TRUE(reach(rig, "Hovering")) << rig.daemon().log();
  rig.mark();
  rig.link().set_both(lossy(p));
  rig.hold(5.0);
  const std::string during = rig.log_since_mark();
  const bool faulted = during.find("-> Landing") != std::string::npos;
  if (p < 0.5) {
    EXPECT_FALSE(faulted) << during;
  }
  const Verdict v = land_after(rig);
  rig.link().clear();
  EXPECT_EQ(v.outcome, "landed") << v.to_string() << "\n" << rig.log_since_mark();
  const auto records = rig.records();
  EXPECT_TRUE(records.whole);
  rig.report("link loss " + std::to_string(static_cast<int>(p * 100)) + " %",
             faulted ? "link fault: landing" : "none (ridden out)",
             faulted ? rig.latency_ms("-> Landing") : std::nullopt, v, records_text(records));
}

INSTANTIATE_TEST_SUITE_P(Faults, LinkLoss, ::testing::Values(0.1, 0.3, 0.6),
                         [](const ::testing::TestParamInfo<double>& i) {
                           return std::to_string(static_cast<int>(i.param * 100)) + "pct";
                         });

// A blackout longer than the limit: hoopd lands, and the landing reaches the vehicle once the
// link is back (the firmware has held its thrust, levelled, meanwhile).
class LinkBlackout : public ::testing::TestWithParam<double> {};

TEST_P(LinkBlackout, IsALanding) {
  const double seconds = GetParam();
  FaultRig rig;
  ASSERT_TRUE(reach(rig, "Hovering")) << rig.daemon().log();
  rig.mark();
  rig.link().set_both(cut());
  rig.hold(seconds);
  rig.link().clear();
  ASSERT_TRUE(rig.daemon().wait_log("-> Landing")) << rig.daemon().log();
  const auto latency = rig.latency_ms("-> Landing");
  ASSERT_TRUE(latency);
  EXPECT_GE(*latency, 200.0) << "not before the limit (0.25 s)";
  EXPECT_LE(*latency, 1000.0);
  rig.wait_settled(30.0);
  const Verdict v = rig.verdict();
  EXPECT_EQ(v.outcome, "landed") << v.to_string() << "\n" << rig.log_since_mark();
  double lowest = INFINITY;  // while the link was out
  int rows = 0;
  for (const TruthRow& r : rig.truth()) {
    if (r.t >= rig.mark_t() && r.t <= rig.mark_t() + seconds) {
      lowest = std::min(lowest, r.z);
      ++rows;
    }
  }
  ASSERT_GT(rows, 0) << "the world's truth has no row while the link was out";
  EXPECT_GT(lowest, 1.8) << "the firmware held the hover while the link was out";
  const auto records = rig.records();
  EXPECT_TRUE(records.whole);
  EXPECT_NE(rig.log_since_mark().find("fault: "), std::string::npos) << "the fault is said";
  rig.report("link blackout " + std::to_string(static_cast<int>(seconds * 1000)) + " ms",
             "link fault: landing", latency, v,
             records_text(records) + ", lowest " + std::to_string(std::lround(lowest * 100)) +
                 " cm while out");
}

INSTANTIATE_TEST_SUITE_P(Faults, LinkBlackout, ::testing::Values(0.3, 1.0),
                         [](const ::testing::TestParamInfo<double>& i) {
                           return std::to_string(static_cast<int>(i.param * 1000)) + "ms";
                         });

// Nothing reaches the vehicle for good: hoopd can only say so; the firmware's watchdog stops
// the motors 2 s after the last setpoint and the vehicle falls from its hover. No software on
// the ground can do better (there is no path to the vehicle); the record says it fell.
TEST(Faults, APermanentLinkCutEndsInTheFirmwaresStop) {
  FaultRig rig;
  ASSERT_TRUE(reach(rig, "Hovering")) << rig.daemon().log();
  rig.mark();
  rig.link().set_both(cut());
  ASSERT_TRUE(rig.daemon().wait_log("-> Landing")) << rig.daemon().log();
  const auto latency = rig.latency_ms("-> Landing");
  rig.wait_settled(30.0);
  const Verdict v = rig.verdict();
  EXPECT_EQ(v.outcome, "fell") << v.to_string();
  ASSERT_TRUE(v.touchdown_t);
  EXPECT_GE(*v.touchdown_t - rig.mark_t(), 2.0) << "the firmware held on for its 2 s";
  EXPECT_TRUE(rig.truth().back().locked) << "the firmware's watchdog stopped the motors";
  EXPECT_TRUE(rig.daemon().wait_log("it fell")) << rig.log_since_mark();
  const auto records = rig.records();
  EXPECT_TRUE(records.whole);
  rig.report("link cut for good", "link fault: landing (nothing reaches the vehicle)", latency, v,
             records_text(records) + ", 'it fell' recorded");
}

}  // namespace
