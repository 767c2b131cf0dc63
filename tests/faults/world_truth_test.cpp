// The fault table's verdicts (world_truth.hpp) on made-up truth: each word for the motion
// that earns it, and a dive through thrust 0 that is no stop.

#include "tests/faults/world_truth.hpp"

#include <gtest/gtest.h>

namespace {

using hoop::testing::judge;
using hoop::testing::TruthRow;

// A vertical flight: up at 1 m/s to `top`, holding `hold` s, then down at `down` m/s, motors
// on throughout and stopped on the floor (or stopped at `stop_at` m, falling from there).
std::vector<TruthRow> flight(double top, double down, double stop_at = -1.0) {
  std::vector<TruthRow> rows;
  double t = 0.0, z = 0.0, v = 0.0;
  auto push = [&](bool ground, unsigned thrust) {
    TruthRow r;
    r.t = t;
    r.z = z;
    r.vz = v;
    r.ground = ground;
    r.thrust = thrust;
    rows.push_back(r);
    t += 0.01;
  };
  push(true, 0);
  for (v = 1.0; z < top; z += 0.01) push(false, 45000);
  for (v = 0.0; t < top + 1.0;) push(false, 40000);
  bool stopped = false;
  for (v = -down; z > 0.0;) {
    stopped = stopped || (stop_at >= 0.0 && z <= stop_at);
    if (stopped) v -= 9.81 * 0.01;
    z += v * 0.01;
    if (z <= 0.0) break;
    push(false, stopped ? 0 : 38000);
  }
  z = 0.0;
  v = 0.0;
  for (int i = 0; i < 50; ++i) push(true, 0);
  return rows;
}

TEST(WorldTruth, EachOutcomeForTheMotionThatEarnsIt) {
  EXPECT_EQ(judge(flight(2.0, 0.4), 0.0).outcome, "landed");
  EXPECT_EQ(judge(flight(2.0, 1.2), 0.0).outcome, "descended");
  EXPECT_EQ(judge(flight(2.0, 3.0), 0.0).outcome, "fell");
  const auto stopped = judge(flight(2.0, 0.4, 1.5), 0.0);
  EXPECT_EQ(stopped.outcome, "fell") << "motors stopped at 1.5 m";
  EXPECT_NEAR(stopped.stop_height, 1.5, 0.02);
  EXPECT_EQ(judge(flight(4.5, 0.4), 0.0).outcome, "flew away") << "1 m over a 3.5 m fence";
  auto rows = flight(2.0, 0.4);
  rows.resize(rows.size() / 2);
  EXPECT_EQ(judge(rows, 0.0).outcome, "flying");
  EXPECT_EQ(judge(flight(2.0, 0.4), 1e9).outcome, "no record") << "nothing after `from`";
}

TEST(WorldTruth, AMomentOfZeroThrustInTheAirIsNoStop) {
  auto rows = flight(2.0, 0.4);
  rows[300].thrust = 0;  // in the hold at 2 m
  const auto v = judge(rows, 0.0);
  EXPECT_EQ(v.outcome, "landed");
  EXPECT_LT(v.stop_height, 0.3);
}

TEST(WorldTruth, TheTouchdownSpeedIsTheLastAirborneRowsSpeed) {
  const auto v = judge(flight(2.0, 1.2), 0.0);
  ASSERT_TRUE(v.touchdown_t);
  EXPECT_NEAR(v.touchdown_v, 1.2, 1e-9);
  EXPECT_NEAR(v.max_z, 2.0, 0.02);
}

}  // namespace
