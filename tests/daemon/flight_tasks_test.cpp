#include "daemon/flight_tasks.hpp"
#include "tests/shipped_settings.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "io/wire/crtp_commander.hpp"
#include "tests/core/slq/slq_fixtures.hpp"

namespace hoop::daemon {
namespace {

flight::PipelineSettings settings() {
  flight::PipelineSettings s = hoop::testing::shipped_settings();
  s.planner = slq::testing::sim_settings();
  return s;
}

flight::PlanRequest rising_hoop_request(double t) {
  flight::PlanRequest r;
  r.t = t;
  r.x0 = model::QuadModel::hover_state({-1, 0, 2});
  r.hoop = {t, {0, 0, 1.6}, {0, 0, 4.0}, {1, 0, 0}};
  r.cold = true;
  return r;
}

std::int64_t fake_ns = 0;
std::int64_t fake_clock() {
  return fake_ns += 1'000'000;  // every reading 1 ms later
}

TEST(PlannerTask, HoldsTheAnswerBackByTheConfiguredDelay) {
  const auto s = settings();
  flight::Replanner replanner(s);
  PlanExchange x;
  PlannerTask planner(replanner, x, {0.004, false}, 0.01);
  planner.run(1.0);
  EXPECT_FALSE(x.outcome) << "nothing was asked";
  x.request = rising_hoop_request(1.0);
  planner.run(1.0);
  EXPECT_FALSE(x.request);
  ASSERT_TRUE(x.outcome);
  EXPECT_EQ(x.outcome->status, flight::PlanStatus::kSolved);
  EXPECT_DOUBLE_EQ(x.ready_at, 1.004);
  EXPECT_EQ(x.plan, &replanner.plan());
  EXPECT_TRUE(x.plan->valid);
}

TEST(PlannerTask, AMeasuredDelayIsTheSolvesOwnTime) {
  const auto s = settings();
  flight::Replanner replanner(s, &fake_clock);
  PlanExchange x;
  PlannerTask planner(replanner, x, {0.004, true}, 0.01);
  x.request = rising_hoop_request(2.0);
  planner.run(2.0);
  ASSERT_TRUE(x.outcome);
  EXPECT_GT(x.outcome->solve_ns, 0);
  EXPECT_DOUBLE_EQ(x.ready_at, 2.0 + static_cast<double>(x.outcome->solve_ns) * 1e-9);
}

TEST(PlannerTask, RefusesANegativeDelay) {
  const auto s = settings();
  flight::Replanner replanner(s);
  PlanExchange x;
  EXPECT_THROW(PlannerTask(replanner, x, {-0.001, false}, 0.01), std::invalid_argument);
}

class CountingSink final : public SetpointSink {
 public:
  void send(double t, const firmware::LegacySetpoint& setpoint) override {
    ++sent;
    last = t;
    bytes = io::wire::encode_legacy_setpoint(setpoint);
  }
  int sent = 0;
  double last = -1.0;
  io::wire::CrtpPacket bytes;
};

// Not flying, the setpoint is the all-zero one, to the byte (no -0.0 from a negated zero
// pitch or yaw rate): motors off, and the firmware's thrust lock released.
TEST(ControlTask, OnTheGroundTheSetpointIsAllZeroBytes) {
  const auto s = settings();
  flight::FlightPipeline pipeline(s);
  PlanExchange x;
  CountingSink sink;
  ControlTask control(pipeline, x, sink);
  control.run(0.01);
  ASSERT_EQ(sink.sent, 1);
  ASSERT_EQ(sink.bytes.size, io::wire::kLegacySetpointSize);
  for (std::size_t i = 0; i < sink.bytes.size; ++i) {
    EXPECT_EQ(sink.bytes.payload[i], 0) << "byte " << i;
  }
}

TEST(ControlTask, SendsEveryTickAndTakesAnAnswerOnlyOnceItIsReady) {
  const auto s = settings();
  flight::FlightPipeline pipeline(s);
  flight::Replanner replanner(s);
  PlanExchange x;
  CountingSink sink;
  ControlTask control(pipeline, x, sink);
  EXPECT_DOUBLE_EQ(control.period(), s.control_period);
  x.outcome = flight::PlanOutcome{};
  x.plan = &replanner.plan();
  x.ready_at = 0.015;
  control.run(0.01);
  EXPECT_TRUE(x.outcome) << "not ready before 0.015";
  control.run(0.02);
  EXPECT_FALSE(x.outcome) << "delivered (and dropped: the pipeline is not tracking)";
  EXPECT_EQ(sink.sent, 2);
  EXPECT_DOUBLE_EQ(sink.last, 0.02);
  EXPECT_FALSE(x.request) << "a disarmed pipeline asks for no plan";
}

// Where the tasks' exceptions go, as the flight runtime's sink receives them.
struct RecordingSink final : ExceptionSink {
  void on_exception(const char* task, double, const char* what, bool stopped) noexcept override {
    seen.push_back(std::string(task) + ": " + what + (stopped ? " (stopped)" : ""));
  }
  std::vector<std::string> seen;
};

// Hooks whose before_tick throws while `throwing` is set.
struct ThrowingHooks final : ControlHooks {
  void before_tick(double) override {
    if (throwing) throw std::logic_error("a check failed");
  }
  void after_tick(double, const firmware::LegacySetpoint&) override { ++after; }
  bool throwing = false;
  int after = 0;
};

TEST(ControlTask, AnExceptionIsTheFailsafeAndASecondInARowAKill) {
  const auto s = settings();
  flight::FlightPipeline pipeline(s);
  PlanExchange x;
  CountingSink sink;
  ThrowingHooks hooks;
  RecordingSink exceptions;
  ControlTask control(pipeline, x, sink, &hooks, nullptr, &exceptions);
  control.run(0.01);
  EXPECT_EQ(sink.sent, 1);
  hooks.throwing = true;
  EXPECT_NO_THROW(control.run(0.02));
  EXPECT_EQ(sink.sent, 1) << "the tick that threw sent nothing";
  EXPECT_EQ(pipeline.state(), trial::State::kDisarmed) << "on the ground the failsafe is refused";
  EXPECT_NO_THROW(control.run(0.03));
  EXPECT_EQ(pipeline.state(), trial::State::kEmergency) << "a second in a row: the kill";
  hooks.throwing = false;
  control.run(0.04);
  EXPECT_EQ(sink.sent, 2);
  hooks.throwing = true;
  control.run(0.05);  // after a clean tick, a first again
  EXPECT_EQ(control.exceptions(), 3u);
  const std::vector<std::string> expected{
      "control: a check failed", "control: a check failed (stopped)", "control: a check failed"};
  EXPECT_EQ(exceptions.seen, expected);
}

// A solve that throws (the flight software's checks a request could violate).
struct ThrowingSolver final : flight::PlanSolver {
  flight::PlanOutcome solve(const flight::PlanRequest&) override {
    throw std::invalid_argument("t_wp nan");
  }
  const slq::Plan& plan() const override { return empty; }
  slq::Plan empty{10};
};

TEST(PlannerTask, AnExceptionFromTheSolveIsAnsweredAsARefusedPlan) {
  ThrowingSolver solver;
  PlanExchange x;
  RecordingSink exceptions;
  PlannerTask planner(solver, x, {0.004, false}, 0.01, &exceptions);
  x.request = rising_hoop_request(1.0);
  EXPECT_NO_THROW(planner.run(1.0));
  ASSERT_TRUE(x.outcome);
  EXPECT_EQ(x.outcome->status, flight::PlanStatus::kRefused);
  EXPECT_DOUBLE_EQ(x.outcome->requested_at, 1.0);
  ASSERT_EQ(exceptions.seen.size(), 1u);
  EXPECT_EQ(exceptions.seen[0], "planner: t_wp nan");
  EXPECT_EQ(planner.exceptions(), 1u);
}

}  // namespace
}  // namespace hoop::daemon
