#include "daemon/virtual_scheduler.hpp"

#include <gtest/gtest.h>

#include <string>
#include <vector>

namespace hoop::daemon {
namespace {

class Recorder final : public Task {
 public:
  Recorder(const char* name, double period, std::vector<std::string>& log)
      : name_(name), period_(period), log_(log) {}
  const char* name() const override { return name_; }
  double period() const override { return period_; }
  void run(double now) override { log_.push_back(std::string(name_) + "@" + std::to_string(now)); }

 private:
  const char* name_;
  double period_;
  std::vector<std::string>& log_;
};

TEST(VirtualScheduler, RunsDueTasksOnTheirGridInTheOrderAdded) {
  std::vector<std::string> log;
  Recorder fast("fast", 0.002, log), slow("slow", 0.004, log);
  VirtualScheduler s;
  s.add(fast);
  s.add(slow);
  for (int step = 0; step <= 4; ++step) s.run_due(step * 0.001);
  const std::vector<std::string> expected{
      "fast@" + std::to_string(0.0), "slow@" + std::to_string(0.0), "fast@" + std::to_string(0.002),
      "fast@" + std::to_string(0.004), "slow@" + std::to_string(0.004)};
  EXPECT_EQ(log, expected);
  EXPECT_EQ(s.skipped(), 0);
}

TEST(VirtualScheduler, ACoarseStepRunsATaskOnceAndSkipsAhead) {
  std::vector<std::string> log;
  Recorder t("t", 0.01, log);
  VirtualScheduler s;
  s.add(t);
  s.run_due(0.0);
  s.run_due(0.035);  // passed 0.01, 0.02 and 0.03
  s.run_due(0.039);  // next is 0.04: not yet
  s.run_due(0.04);
  EXPECT_EQ(log.size(), 3u);
  EXPECT_EQ(s.skipped(), 2);
}

TEST(VirtualScheduler, RefusesAPeriodThatIsNotPositive) {
  std::vector<std::string> log;
  Recorder zero("zero", 0.0, log), nan("nan", std::numeric_limits<double>::quiet_NaN(), log);
  VirtualScheduler s;
  EXPECT_THROW(s.add(zero), std::invalid_argument);
  EXPECT_THROW(s.add(nan), std::invalid_argument);
  EXPECT_EQ(s.size(), 0u);
}

}  // namespace
}  // namespace hoop::daemon
