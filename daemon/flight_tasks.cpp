#include "daemon/flight_tasks.hpp"

#include <cmath>

#include "core/util/check.hpp"

namespace hoop::daemon {

bool PlanExchange::take_answer(double now, flight::PlanOutcome& o, const slq::Plan*& p) {
  if (!outcome || ready_at > now + 1e-12) return false;
  o = *outcome;
  p = plan;
  outcome.reset();
  return true;
}

std::optional<flight::PlanRequest> PlanExchange::take_request() {
  std::optional<flight::PlanRequest> r = request;
  request.reset();
  return r;
}

void PlanExchange::post_answer(const flight::PlanOutcome& o, const slq::Plan& p, double ready) {
  outcome = o;
  plan = &p;
  ready_at = ready;
}

ControlTask::ControlTask(flight::FlightPipeline& pipeline, PlanChannel& channel, SetpointSink& sink,
                         ControlHooks* hooks, const std::atomic<std::uint32_t>* wake)
    : pipeline_(pipeline),
      channel_(channel),
      sink_(sink),
      hooks_(hooks),
      wake_(wake),
      period_(pipeline.settings().control_period) {}

void ControlTask::run(double now) {
  if (hooks_) hooks_->before_tick(now);
  flight::PlanOutcome outcome;
  const slq::Plan* plan = nullptr;
  if (channel_.take_answer(now, outcome, plan)) {
    pipeline_.deliver(outcome, *plan);
    if (hooks_) hooks_->on_plan(*plan);
  }
  const control::LegacySetpoint setpoint = pipeline_.tick(now);
  sink_.send(now, setpoint);
  if (auto request = pipeline_.take_plan_request()) channel_.post_request(*request);
  if (hooks_) hooks_->after_tick(now, setpoint);
}

PlannerTask::PlannerTask(flight::Replanner& replanner, PlanChannel& channel, ComputeDelay delay,
                         double period)
    : replanner_(replanner), channel_(channel), delay_(delay), period_(period) {
  HOOP_CHECK(std::isfinite(delay.seconds) && delay.seconds >= 0.0,
             "compute delay = " << delay.seconds << " s");
}

void PlannerTask::run(double now) {
  const std::optional<flight::PlanRequest> request = channel_.take_request();
  if (!request) return;
  const flight::PlanOutcome outcome = replanner_.solve(*request);
  const double delay =
      delay_.measured ? static_cast<double>(outcome.solve_ns) * 1e-9 : delay_.seconds;
  channel_.post_answer(outcome, replanner_.plan(), now + delay);
}

}  // namespace hoop::daemon
