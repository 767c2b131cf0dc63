#pragma once
// Everything between a mocap frame and an attitude command, for one vehicle, as a composition
// of one-idea units (docs/design.md "The controller", "The trial state machine"):
//   - MocapEstimator: the observers, outlier gates and motion fits (mocap_estimator.hpp);
//   - TrialCommander: the trial state, arming checks and failsafes (trial_commander.hpp);
//   - ReplanSchedule: when to replan, commit and call the crossing passed (replan_schedule.hpp);
//   - ReferenceGenerator: what the loop tracks in each state (reference_generator.hpp);
//   - the position loop (control/position_controller.hpp), the thrust scale learned in hover
//     (estimation/thrust_scale.hpp) and the blind descent (blind_descent.hpp).
// What is left here is the trial's progress from tick to tick and what entering a state takes.
//
// It is driven from outside: on_mocap() for every frame, tick() every control period. When a
// replan is due, tick() leaves a PlanRequest for the planner task (take_plan_request()), which
// solves it with a Replanner and hands back the outcome and plan (deliver()): in virtual time
// from the same thread, the answer held back by the modelled compute delay
// (daemon/flight_tasks.hpp), in the real-time daemon from the planner's own thread. Sized at
// construction; nothing here allocates.

#include <array>
#include <optional>
#include <string_view>

#include "core/control/attitude_command.hpp"
#include "core/control/position_controller.hpp"
#include "core/estimation/hoop_predictor.hpp"
#include "core/estimation/thrust_scale.hpp"
#include "core/flight/arming_checks.hpp"
#include "core/flight/dead_reckoning.hpp"
#include "core/flight/fault.hpp"
#include "core/flight/mocap_estimator.hpp"
#include "core/flight/mocap_frame.hpp"
#include "core/flight/pipeline_settings.hpp"
#include "core/flight/plan_request.hpp"
#include "core/flight/reference_generator.hpp"
#include "core/flight/replan_schedule.hpp"
#include "core/flight/startup.hpp"
#include "core/flight/tick_record.hpp"
#include "core/flight/trial_commander.hpp"
#include "core/flight/vehicle_health.hpp"
#include "core/slq/plan.hpp"
#include "core/trial/state_machine.hpp"

namespace hoop::flight {

struct PipelineStats {
  int replans = 0;
  int failed_replans = 0;
  double t_wp = 0.0;           // the last prediction's crossing time
  double last_solve_ms = 0.0;  // with a clock; 0 without
  static constexpr int kMaxSolves = 16;
  std::array<double, kMaxSolves> solve_ms{};  // per replan of the current trial
  int faults = 0;
  Fault last_fault = Fault::kNone;  // why the last fault was raised
  std::uint64_t coasted_ticks = 0;  // ticks flown on the plan alone, no new sample for 50 ms
  double blind_since = -1.0;        // s the current blind descent began; -1 when not in one
  bool dry = false;                 // the trial under way is a dry run
  int planner_busy = 0;       // replan slots skipped because the last request had no answer yet
  long outliers = 0;          // mocap samples of either body not believed (OutlierGate)
  double thrust_scale = 1.0;  // learned in hover, frozen in a trial (estimation/thrust_scale)
};

class FlightPipeline final : private StateEntry {
 public:
  explicit FlightPipeline(const PipelineSettings& settings);
  // Its commander calls back into it (StateEntry): a copy would call the original.
  FlightPipeline(const FlightPipeline&) = delete;
  FlightPipeline& operator=(const FlightPipeline&) = delete;

  // An operator command (arm, disarm, takeoff, trigger, land, kill). `dry` (with trigger only):
  // a dry-run trial, in which the throw is tracked, predicted and replanned as in a real one
  // while the vehicle holds its hover (nothing planned is flown). An arm must pass every
  // arming check (arming_checks.hpp); the one it failed is last_arm_refusal().
  Result<trial::State, trial::Refusal> command(trial::Event event, bool dry = false);
  std::optional<ArmCheck> last_arm_refusal() const { return commander_.last_arm_refusal(); }
  // The vehicle's link, battery and firmware, as its link last reported them: what arming
  // checks and what the link and battery failsafes watch. Reported before every tick.
  void on_vehicle(const VehicleHealth& health) { commander_.on_vehicle(health); }
  // At start-up, before the first tick that may send (core/flight/startup.hpp): what is known
  // of the vehicle at t, from the mocap and the link reported so far. A vehicle found in the
  // air is taken over here (Disarmed → Landing, landed from where it is). Once it is decided
  // (not kWaiting, which lasts at most settings.startup_hold from the first call), every later
  // call returns the same.
  Startup start_up(double t);
  // A vehicle found in the air (fresh mocap above the ground, its link up): taken over and
  // landed from where it is (Disarmed → Landing). Refused otherwise. start_up() calls it.
  Result<trial::State, trial::Refusal> take_over(double t);
  // Whether the quad's last position is on the ground (below kGroundHeight): what arming
  // needs, and what a start-up takes as "not airborne".
  bool quad_on_ground() const;
  // Above this height (m) the quad is in the air: arming is refused, start-up takes it over.
  static constexpr double kGroundHeight = 0.2;
  // A fault: the configured failsafe, with `why` kept as stats().last_fault. The pipeline
  // raises its own; a caller raises what it found (an exception in its tick).
  Result<trial::State, trial::Refusal> fault(Fault why);
  // Which poses the estimator took (MocapEstimator::on_mocap).
  MocapEstimator::Taken on_mocap(const MocapFrame& frame);
  // One control tick at time t: the trial logic, a replan when one is due, and the command for
  // the vehicle's attitude loop, its thrust through the learned scale (motors off, all zero,
  // when not flying; the link encodes it: io/wire/crtp_commander.hpp). Ticks come every
  // control period, or sooner (the real-time daemon ticks on mocap frames).
  control::AttitudeCommand tick(double t);
  // The replan the last tick asked for, once: the planner task takes it and answers with
  // deliver(). No new request is made while one is unanswered.
  std::optional<PlanRequest> take_plan_request();
  // The planner's answer: a solved plan starts being flown now (copied into preallocated
  // storage), and the commit rule is applied; answers that arrive after the trial left
  // tracking, or for an earlier trial, are dropped.
  void deliver(const PlanOutcome& outcome, const slq::Plan& plan);

  trial::State state() const { return commander_.state(); }
  const PipelineStats& stats() const { return stats_; }
  // What the last tick decided (the flight log's row): estimate, plan, reference, command.
  const TickRecord& last_tick() const { return record_; }
  const slq::Plan& flying_plan() const { return flying_; }
  // The hoop prediction of the last successful replan, if any.
  const std::optional<slq::ProjectileWaypoint>& waypoint() const { return waypoint_; }
  bool has_plan() const { return flying_.valid; }
  const PipelineSettings& settings() const { return settings_; }
  // What the pipeline believes of the bodies (the runtime's status reports the same).
  const MocapEstimator& estimator() const { return estimator_; }
  // What the vehicle is believed to be doing through a mocap gap (what a blind descent brakes).
  const DeadReckoning& reckoning() const { return reckoning_; }

 private:
  // What entering a state takes: the loop reset, a take-off's or a landing's start, ... The
  // commander calls it on every change.
  void enter(trial::State from, trial::State to) override;
  // tick() before the fault record is synced.
  control::AttitudeCommand step(double t);
  void record(double t, const control::AttitudeCommand& command);
  // The trial's progress, to the commander.
  Result<trial::State, trial::Refusal> event(trial::Event e) { return commander_.event(e); }
  ArmingFacts arming_facts() const;
  // The commander's fault count and last fault, into stats_ (after each call into the pipeline).
  void sync_faults();
  // The hover thrust the vehicle is really using: nominal plus the altitude loop's integral.
  double used_hover_thrust() const;
  void request_replan(double t);
  void apply_commit_rule(double t);
  void track(double t);
  // Whether the vehicle is holding a hover the thrust scale may be learned from.
  bool learning_thrust(double t) const;
  control::AttitudeCommand send(control::AttitudeCommand c) const;

  PipelineSettings settings_;
  double thrust_limit_;
  TrialCommander commander_;

  MocapEstimator estimator_;
  estimation::ThrustScale thrust_scale_;
  std::optional<slq::ProjectileWaypoint> waypoint_;
  control::PositionController controller_;

  std::optional<PlanRequest> request_;
  ReplanSchedule schedule_;
  ReferenceGenerator references_;
  double last_tick_ = 0.0;
  double tick_dt_ = 0.0;  // this tick's time since the last
  slq::Plan flying_;
  double settled_since_ = -1.0;
  BlindPlan blind_;
  // The loop's memory for coasting through a mocap gap (kCoastAfter in the .cpp).
  struct Coast {
    double sample_time = -1.0;  // capture time of the last quad sample the loop saw...
    double seen_at = -1.0;      // ...and the tick time it first saw it
    Eigen::Vector3d position_error = Eigen::Vector3d::Zero();  // measured - reference
    Eigen::Vector3d velocity_error = Eigen::Vector3d::Zero();
  } coast_;
  // The quad's velocity and attitude through a mocap gap, from the commands sent since the
  // last sample: what the blind descent brakes.
  DeadReckoning reckoning_;
  control::AttitudeCommand flown_;  // the last command, in the loop's nominal newtons
  bool coasting(double t) const;
  double waiting_since_ = -1.0;
  double startup_since_ = -1.0;  // the first start_up() call
  Startup startup_ = Startup::kWaiting;
  double goal_reached_at_ = -1.0;
  double landing_floor_at_ = -1.0;  // s: when the landing's reference reached the floor
  PipelineStats stats_;
  std::uint64_t plans_ = 0;           // solved plans flown since construction: each plan's number
  Vec3 predicted_centre_ = kUnknown;  // the hoop's centre at the last plan's t_wp
  TickRecord record_;
};

}  // namespace hoop::flight
