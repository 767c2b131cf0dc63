#pragma once
// The flight software as scheduler tasks: the 100 Hz control task (the pipeline's tick, the
// setpoint out, plans in) and the planner task (answers the control task's replan requests).
// They meet only in a PlanChannel. Under the virtual scheduler both run in one thread and meet
// in a PlanExchange, which holds the planner's answer back by the modelled compute delay; the
// real-time daemon runs the same tasks in two threads that meet in a LockFreePlanChannel
// (daemon/lockfree_plan_channel.hpp).

#include <optional>
#include <string_view>

#include "config/runtime_settings.hpp"
#include "core/firmware/legacy_setpoint.hpp"
#include "core/flight/flight_pipeline.hpp"
#include "core/flight/replanner.hpp"
#include "daemon/rt/task.hpp"

namespace hoop::daemon {

class PlanChannel {
 public:
  virtual ~PlanChannel() = default;
  // Control side: a replan request (at most one is unanswered, by the pipeline's protocol).
  virtual void post_request(const flight::PlanRequest& request) = 0;
  // Control side: the answer to fly from `now`, if one is ready. `plan` stays valid until
  // the next call.
  virtual bool take_answer(double now, flight::PlanOutcome& outcome, const slq::Plan*& plan) = 0;
  // Planner side: the request to answer, once.
  virtual std::optional<flight::PlanRequest> take_request() = 0;
  // Planner side: the answer, to be flown from `ready_at` on (virtual time; real time is
  // already past the solve when it is posted).
  virtual void post_answer(const flight::PlanOutcome& outcome, const slq::Plan& plan,
                           double ready_at) = 0;
};

// The virtual-time channel: one value slot each way, in one thread.
struct PlanExchange final : PlanChannel {
  std::optional<flight::PlanRequest> request;  // control → planner
  std::optional<flight::PlanOutcome> outcome;  // planner → control, from `ready_at` on
  double ready_at = 0.0;
  const slq::Plan* plan = nullptr;  // the planner's plan, valid with `outcome`

  void post_request(const flight::PlanRequest& r) override { request = r; }
  bool take_answer(double now, flight::PlanOutcome& o, const slq::Plan*& p) override;
  std::optional<flight::PlanRequest> take_request() override;
  void post_answer(const flight::PlanOutcome& o, const slq::Plan& p, double ready) override;
};

// Where setpoints go: the radio link, or the simulated world's radio.
class SetpointSink {
 public:
  virtual ~SetpointSink() = default;
  virtual void send(double t, const firmware::LegacySetpoint& setpoint) = 0;
};

// What the real-time daemon adds around a tick, in the control thread: mocap frames and
// operator commands in before it, the state published after it. In virtual time the trial
// loop does these itself.
class ControlHooks {
 public:
  virtual ~ControlHooks() = default;
  virtual void before_tick(double now) = 0;
  virtual void after_tick(double now, const firmware::LegacySetpoint& setpoint) = 0;
  // A plan from the planner was handed to the pipeline this tick (for telemetry).
  virtual void on_plan(const slq::Plan& /*plan*/) {}
};

class ControlTask final : public Task {
 public:
  // `wake`: the word that wakes the task on new mocap (real time; see Task::wake_word).
  // `exceptions`: where an exception from a tick is reported (none: it is only acted on).
  ControlTask(flight::FlightPipeline& pipeline, PlanChannel& channel, SetpointSink& sink,
              ControlHooks* hooks = nullptr, const std::atomic<std::uint32_t>* wake = nullptr,
              ExceptionSink* exceptions = nullptr);
  const char* name() const override { return "control"; }
  double period() const override { return period_; }
  // A plan that is ready is flown from this tick; then the tick, its setpoint, and its
  // replan request, if any (with the hooks, if any, before and after). Never throws: an
  // exception from any of it (a violated check, a value taken from an error) is the
  // pipeline's failsafe, Fault::kControlException (Landing when flying), and a second in a row, or
  // one from the failsafe itself, is a kill (motors off): a loop that cannot tick cannot
  // fly a landing either.
  void run(double now) override;
  const std::atomic<std::uint32_t>* wake_word() const override { return wake_; }
  std::uint64_t exceptions() const { return exceptions_; }

 private:
  void tick(double now);
  void contain(double now, const char* what) noexcept;

  flight::FlightPipeline& pipeline_;
  PlanChannel& channel_;
  SetpointSink& sink_;
  ControlHooks* hooks_;
  const std::atomic<std::uint32_t>* wake_;
  ExceptionSink* exceptions_sink_;
  double period_;
  std::uint64_t exceptions_ = 0;
  int failing_ = 0;  // ticks in a row that threw
};

// How long a solve takes in virtual time (config/runtime_settings.hpp).
using config::ComputeDelay;

class PlannerTask final : public Task {
 public:
  // Polls for requests every `period` (the control period: a request waits at most that).
  PlannerTask(flight::PlanSolver& replanner, PlanChannel& channel, ComputeDelay delay,
              double period, ExceptionSink* exceptions = nullptr);
  const char* name() const override { return "planner"; }
  double period() const override { return period_; }
  // Never throws: an exception from the solve is answered as a refused plan (the pipeline's
  // failsafe for one) and reported.
  void run(double now) override;
  std::uint64_t exceptions() const { return exceptions_; }

 private:
  flight::PlanSolver& replanner_;
  PlanChannel& channel_;
  ComputeDelay delay_;
  double period_;
  ExceptionSink* exceptions_sink_;
  std::uint64_t exceptions_ = 0;
};

}  // namespace hoop::daemon
