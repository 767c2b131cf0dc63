#pragma once
// The flight software as scheduler tasks: the 100 Hz control task (the pipeline's tick, the
// setpoint out, plans in) and the planner task (answers the control task's replan requests).
// They meet only in a PlanExchange. Under the virtual scheduler both run in one thread and the
// planner's answer is held back by the modelled compute delay; the real-time daemon (issue 5)
// puts the same exchange behind lock-free boards.

#include <optional>

#include "core/control/legacy_setpoint.hpp"
#include "core/flight/flight_pipeline.hpp"
#include "core/flight/replanner.hpp"
#include "daemon/task.hpp"

namespace hoop::daemon {

struct PlanExchange {
  std::optional<flight::PlanRequest> request;  // control → planner
  std::optional<flight::PlanOutcome> outcome;  // planner → control, from `ready_at` on
  double ready_at = 0.0;
  const slq::Plan* plan = nullptr;  // the planner's plan, valid with `outcome`
};

// Where setpoints go: the radio link, or the simulated world's radio.
class SetpointSink {
 public:
  virtual ~SetpointSink() = default;
  virtual void send(double t, const control::LegacySetpoint& setpoint) = 0;
};

class ControlTask final : public Task {
 public:
  ControlTask(flight::FlightPipeline& pipeline, PlanExchange& exchange, SetpointSink& sink);
  const char* name() const override { return "control"; }
  double period() const override { return period_; }
  // A plan that is ready is flown from this tick; then the tick, its setpoint, and its
  // replan request, if any.
  void run(double now) override;

 private:
  flight::FlightPipeline& pipeline_;
  PlanExchange& exchange_;
  SetpointSink& sink_;
  double period_;
};

// How long a solve takes in virtual time: a configured figure, or the solve's own measured
// time (which needs the replanner's clock, and makes runs depend on the machine).
struct ComputeDelay {
  double seconds = 0.003;
  bool measured = false;
};

class PlannerTask final : public Task {
 public:
  // Polls for requests every `period` (the control period: a request waits at most that).
  PlannerTask(flight::Replanner& replanner, PlanExchange& exchange, ComputeDelay delay,
              double period);
  const char* name() const override { return "planner"; }
  double period() const override { return period_; }
  void run(double now) override;

 private:
  flight::Replanner& replanner_;
  PlanExchange& exchange_;
  ComputeDelay delay_;
  double period_;
};

}  // namespace hoop::daemon
