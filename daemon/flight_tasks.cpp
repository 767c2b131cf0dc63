#include "daemon/flight_tasks.hpp"

#include <cmath>

#include "core/util/check.hpp"

namespace hoop::daemon {

ControlTask::ControlTask(flight::FlightPipeline& pipeline, PlanExchange& exchange,
                         SetpointSink& sink)
    : pipeline_(pipeline),
      exchange_(exchange),
      sink_(sink),
      period_(pipeline.settings().control_period) {}

void ControlTask::run(double now) {
  if (exchange_.outcome && exchange_.ready_at <= now + 1e-12) {
    pipeline_.deliver(*exchange_.outcome, *exchange_.plan);
    exchange_.outcome.reset();
  }
  sink_.send(now, pipeline_.tick(now));
  if (auto request = pipeline_.take_plan_request()) exchange_.request = *request;
}

PlannerTask::PlannerTask(flight::Replanner& replanner, PlanExchange& exchange, ComputeDelay delay,
                         double period)
    : replanner_(replanner), exchange_(exchange), delay_(delay), period_(period) {
  HOOP_CHECK(std::isfinite(delay.seconds) && delay.seconds >= 0.0,
             "compute delay = " << delay.seconds << " s");
}

void PlannerTask::run(double now) {
  if (!exchange_.request) return;
  const flight::PlanOutcome outcome = replanner_.solve(*exchange_.request);
  exchange_.request.reset();
  const double delay =
      delay_.measured ? static_cast<double>(outcome.solve_ns) * 1e-9 : delay_.seconds;
  exchange_.outcome = outcome;
  exchange_.plan = &replanner_.plan();
  exchange_.ready_at = now + delay;
}

}  // namespace hoop::daemon
