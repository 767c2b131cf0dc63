// The replan schedule (core/flight/replan_schedule.hpp): the grid of slots, the one
// unanswered request, the commit rule and the passage.

#include "core/flight/replan_schedule.hpp"

#include <gtest/gtest.h>

namespace hoop::flight {
namespace {

TEST(ReplanSchedule, SlotsFollowAGridFromTheFirstCheckWithHalfATickOfTolerance) {
  ReplanSchedule s(0.05, 0.01, 20, 0.05);
  s.start(1.0);
  EXPECT_TRUE(s.due(1.003)) << "the first check is a slot";
  int slots = 0;
  for (int i = 1; i <= 20; ++i) slots += s.due(1.003 + 0.01 * i) ? 1 : 0;
  EXPECT_EQ(slots, 4) << "every 50 ms over 0.2 s, none slipping to the next tick";
  s.start(5.0);
  EXPECT_TRUE(s.due(5.0)) << "a new trial starts its own grid";
}

TEST(ReplanSchedule, OneRequestIsUnansweredAtATimeAndOldAnswersAreNotThisTrials) {
  ReplanSchedule s(0.05, 0.01, 20, 0.05);
  s.start(2.0);
  EXPECT_FALSE(s.awaiting());
  s.asked();
  EXPECT_TRUE(s.awaiting());
  s.answered();
  EXPECT_FALSE(s.awaiting());
  EXPECT_TRUE(s.current(2.0));
  EXPECT_FALSE(s.current(1.99)) << "asked for in the trial before";
}

TEST(ReplanSchedule, CommitsAfterEnoughReplansOrInsideTheWindow) {
  const ReplanSchedule s(0.05, 0.01, 4, 0.05);
  EXPECT_FALSE(s.commit_due(3, 10.0, 9.0));
  EXPECT_TRUE(s.commit_due(4, 10.0, 9.0));
  EXPECT_TRUE(s.commit_due(1, 10.0, 9.96)) << "the crossing 40 ms away";
  EXPECT_FALSE(s.commit_due(0, 10.0, 9.96)) << "no plan to commit to";
}

TEST(ReplanSchedule, TheCrossingIsBehindTheQuadAFewTenthsAfterIt) {
  EXPECT_FALSE(ReplanSchedule::passed(10.0, 10.0 + ReplanSchedule::kPassedAfter));
  EXPECT_TRUE(ReplanSchedule::passed(10.0, 10.0 + ReplanSchedule::kPassedAfter + 1e-6));
}

}  // namespace
}  // namespace hoop::flight
