#pragma once
// The flight software of one vehicle, whole: the pipeline (state machine, observers, replan
// protocol, references, failsafes), the replanner that answers its requests, and the trial's
// own score from mocap (scoring::TrialFollower), with what passes between them: an accepted
// trigger begins the score, a believed pose feeds it, a delivered plan's forecast goes into it,
// and a tick that ends a trial records it. The daemon's runtime (daemon/flight_runtime.hpp)
// keeps only the threads, rings and boards around it: the control thread calls command(),
// on_mocap(), on_plan() and after_tick() and ticks pipeline(); the planner thread solves on
// replanner(). The two touch disjoint members. Allocation-free after construction.

#include "core/flight/flight_pipeline.hpp"
#include "core/flight/replanner.hpp"
#include "core/scoring/trial_follower.hpp"

namespace hoop::flight {

class FlightSoftware {
 public:
  // `clock` times each solve (SlqSolver::Clock; nullptr: untimed). Throws std::invalid_argument
  // for settings either part refuses.
  FlightSoftware(const PipelineSettings& settings, const scoring::TrialFollowerSettings& scoring,
                 slq::SlqSolver::Clock clock = nullptr);
  FlightSoftware(const FlightSoftware&) = delete;
  FlightSoftware& operator=(const FlightSoftware&) = delete;

  FlightPipeline& pipeline() { return pipeline_; }
  const FlightPipeline& pipeline() const { return pipeline_; }
  Replanner& replanner() { return replanner_; }

  // An operator command (FlightPipeline::command); an accepted trigger begins the trial's score.
  Result<trial::State, trial::Refusal> command(trial::Event event, bool dry = false);
  // A frame into the pipeline; the poses its outlier gate believed go into the trial's score,
  // so that a marker swap is no crossing.
  MocapEstimator::Taken on_mocap(const MocapFrame& frame);
  // A plan the pipeline was handed: in a trial, its forecast of the hoop's passage.
  void on_plan(const slq::Plan& plan);
  // After each tick at `now`: a trial that ended goes into `record` (true).
  bool after_tick(double now, scoring::TrialRecord& record);
  // A trial is being scored: from an accepted trigger until after_tick() has ended it.
  bool scoring_trial() const { return trials_.active(); }

 private:
  FlightPipeline pipeline_;
  Replanner replanner_;
  scoring::TrialFollower trials_;
};

}  // namespace hoop::flight
