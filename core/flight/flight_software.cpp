#include "core/flight/flight_software.hpp"

namespace hoop::flight {

FlightSoftware::FlightSoftware(const PipelineSettings& settings,
                               const scoring::TrialFollowerSettings& scoring,
                               slq::SlqSolver::Clock clock)
    : pipeline_(settings), replanner_(settings, clock), trials_(scoring) {}

Result<trial::State, trial::Refusal> FlightSoftware::command(trial::Event event, bool dry) {
  auto next = pipeline_.command(event, dry);
  if (next && event == trial::Event::kTrigger) trials_.begin(dry);
  return next;
}

MocapEstimator::Taken FlightSoftware::on_mocap(const MocapFrame& f) {
  const MocapEstimator::Taken taken = pipeline_.on_mocap(f);
  if (taken.hoop) {
    trials_.hoop(f.capture_time, f.hoop.position, f.hoop.attitude * Eigen::Vector3d::UnitX());
  }
  if (taken.quad) trials_.quad(f.capture_time, f.quad.position);
  return taken;
}

void FlightSoftware::on_plan(const slq::Plan& plan) {
  if (!plan.valid || plan.knots() <= 0 || !trials_.active() || !pipeline_.waypoint()) return;
  const slq::ProjectileWaypoint& w = *pipeline_.waypoint();
  trials_.forecast(plan.t0, w.passage_time(),
                   slq::ProjectileWaypoint::centre(w.params(), w.passage_time()));
}

bool FlightSoftware::after_tick(double now, scoring::TrialRecord& record) {
  return trials_.follow(pipeline_.state(), now, pipeline_.stats().replans, record);
}

}  // namespace hoop::flight
