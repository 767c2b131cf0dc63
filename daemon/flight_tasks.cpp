#include "daemon/flight_tasks.hpp"

#include <cmath>

#include "core/util/check.hpp"
#include "io/wire/crtp_commander.hpp"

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
                         ControlHooks* hooks, const std::atomic<std::uint32_t>* wake,
                         ExceptionSink* exceptions)
    : pipeline_(pipeline),
      channel_(channel),
      sink_(sink),
      hooks_(hooks),
      wake_(wake),
      exceptions_sink_(exceptions),
      period_(pipeline.settings().control_period) {}

void ControlTask::run(double now) {
  try {
    tick(now);
    failing_ = 0;
  } catch (const std::exception& e) {
    contain(now, e.what());
  } catch (...) {
    contain(now, "an exception that is not a std::exception");
  }
}

void ControlTask::contain(double now, const char* what) noexcept {
  ++exceptions_;
  bool stop = ++failing_ > 1;
  if (!stop) {
    try {
      // In flight the failsafe lands; on the ground it is refused, and nothing flies.
      (void)pipeline_.fault(flight::Fault::kControlException);
    } catch (...) {
      stop = true;
    }
  }
  if (stop) {
    try {
      (void)pipeline_.command(trial::Event::kKill);
    } catch (...) {  // the sink's stop (the radio's) does not need the pipeline
    }
  }
  if (exceptions_sink_) exceptions_sink_->on_exception(name(), now, what, stop);
}

void ControlTask::tick(double now) {
  if (hooks_) hooks_->before_tick(now);
  flight::PlanOutcome outcome;
  const slq::Plan* plan = nullptr;
  if (channel_.take_answer(now, outcome, plan)) {
    pipeline_.deliver(outcome, *plan);
    // Only a solved plan is shown: after a refusal (or a solve that threw) the plan may be
    // half written.
    if (hooks_ && outcome.status == flight::PlanStatus::kSolved) hooks_->on_plan(*plan);
  }
  // Core's command in the Crazyflie's terms, on the power path the pipeline plans with; not
  // flying, the all-zero setpoint (motors off, the thrust lock released), +0 in every field.
  const control::AttitudeCommand command = pipeline_.tick(now);
  const firmware::LegacySetpoint setpoint =
      trial::is_flying(pipeline_.state())
          ? io::wire::to_legacy(command, pipeline_.settings().thrust_map)
          : firmware::LegacySetpoint{};
  sink_.send(now, setpoint);
  if (auto request = pipeline_.take_plan_request()) channel_.post_request(*request);
  if (hooks_) hooks_->after_tick(now, setpoint);
}

PlannerTask::PlannerTask(flight::PlanSolver& replanner, PlanChannel& channel, ComputeDelay delay,
                         double period, ExceptionSink* exceptions)
    : replanner_(replanner),
      channel_(channel),
      delay_(delay),
      period_(period),
      exceptions_sink_(exceptions) {
  HOOP_CHECK(std::isfinite(delay.seconds) && delay.seconds >= 0.0,
             "compute delay = " << delay.seconds << " s");
}

void PlannerTask::run(double now) {
  const std::optional<flight::PlanRequest> request = channel_.take_request();
  if (!request) return;
  flight::PlanOutcome outcome;
  // Reported inside the handler: the text lives as long as the exception.
  const auto refused = [&](const char* what) {
    ++exceptions_;
    outcome = flight::PlanOutcome{};
    outcome.status = flight::PlanStatus::kRefused;
    outcome.requested_at = request->t;
    if (exceptions_sink_) exceptions_sink_->on_exception(name(), now, what, false);
  };
  try {
    outcome = replanner_.solve(*request);
  } catch (const std::exception& e) {
    refused(e.what());
  } catch (...) {
    refused("an exception that is not a std::exception");
  }
  const double delay =
      delay_.measured ? static_cast<double>(outcome.solve_ns) * 1e-9 : delay_.seconds;
  channel_.post_answer(outcome, replanner_.plan(), now + delay);
}

}  // namespace hoop::daemon
