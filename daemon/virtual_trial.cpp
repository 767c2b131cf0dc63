#include "daemon/virtual_trial.hpp"

#include <algorithm>
#include <stdexcept>
#include <string>

#include "config/site.hpp"
#include "core/sim/sim_world.hpp"
#include "core/util/check.hpp"
#include "daemon/virtual_scheduler.hpp"

namespace hoop::daemon {

namespace {

constexpr double kArmAt = 0.1;          // s: mocap has been flowing for a while
constexpr double kAfterCrossing = 1.0;  // s flown after the crossing
constexpr double kMaxTrial = 20.0;      // s, unless an injected fault's window is open
// s after an injected fault begins within which its failsafe must have ended the flight: a
// landing from the geofence's top at 0.4 m/s takes under 10 s.
constexpr double kFailsafeWindow = 15.0;

// The first exception a task caught, kept for the trial to fail with.
struct FirstException final : ExceptionSink {
  void on_exception(const char* task, double now, const char* what, bool) noexcept override {
    if (seen) return;
    seen = true;
    try {
      text = std::string(task) + " task at " + std::to_string(now) + " s: " + what;
    } catch (...) {  // no room for the text: the flag still fails the trial
    }
  }
  bool seen = false;
  std::string text;
};

// A new flying plan, and the true paths, every control tick.
void record(sim::TrialRecording& rec, const flight::FlightPipeline& pipeline, double& plan_t0,
            double t, const sim::SimWorld& world) {
  rec.quad.push_back({t, world.plant().position()});
  if (world.hoop()) rec.hoop.push_back({t, world.hoop()->centre(t)});
  const slq::Plan& plan = pipeline.flying_plan();
  if (!plan.valid || plan.t0 == plan_t0 || !pipeline.waypoint()) return;
  plan_t0 = plan.t0;
  sim::ReplanRecord r;
  r.t = t;
  r.t_wp = pipeline.waypoint()->crossing_time();
  r.predicted_hoop = pipeline.waypoint()->at(r.t_wp).segment<3>(model::kPos);
  for (int k = 0; k <= plan.knots(); ++k) {
    r.path.push_back(
        {plan.time(k), plan.states[static_cast<std::size_t>(k)].segment<3>(model::kPos)});
  }
  rec.replans.push_back(std::move(r));
}

// The control task's setpoints go out over the simulated radio; each new plan's forecast of
// the hoop's passage goes to `forecasts`.
class WorldRadio final : public SetpointSink {
 public:
  WorldRadio(sim::SimWorld& world, const flight::FlightPipeline& pipeline,
             sim::TrialRecording* recording, scoring::ForecastScorer& forecasts,
             const sim::FaultInjection& fault)
      : world_(world),
        pipeline_(pipeline),
        recording_(recording),
        forecasts_(forecasts),
        fault_(fault) {}
  void send(double t, const firmware::LegacySetpoint& setpoint) override {
    if (!fault_.link_cut(t)) world_.send(t, setpoint);
    const slq::Plan& plan = pipeline_.flying_plan();
    if (plan.valid && plan.t0 != forecast_t0_ && pipeline_.waypoint()) {
      forecast_t0_ = plan.t0;
      const slq::ProjectileWaypoint& w = *pipeline_.waypoint();
      forecasts_.forecast(plan.t0, w.passage_time(),
                          slq::ProjectileWaypoint::centre(w.params(), w.passage_time()));
    }
    if (recording_) record(*recording_, pipeline_, plan_t0_, t, world_);
  }

 private:
  sim::SimWorld& world_;
  const flight::FlightPipeline& pipeline_;
  sim::TrialRecording* recording_;
  scoring::ForecastScorer& forecasts_;
  const sim::FaultInjection& fault_;
  double plan_t0_ = -1.0, forecast_t0_ = -1.0;
};

}  // namespace

sim::TrialResult run_trial(const sim::Scenario& sc, const flight::PipelineSettings& settings,
                           const sim::RotorParams& rotors, std::uint64_t seed, int index,
                           const TrialOptions& options) {
  HOOP_CHECK(std::isfinite(options.link_loss) && options.link_loss > 0.0,
             "link_loss = " << options.link_loss << " s (config::trial_settings() fills it)");
  HOOP_CHECK(std::isfinite(options.throw_delay) && options.throw_delay >= 0.0,
             "throw_delay = " << options.throw_delay << " s (config::trial_settings() fills it)");
  const flight::PipelineSettings s = config::flown_at_scenario_site(settings, sc);

  sim::SimWorld world(sc, s.vehicle, rotors, sim::trial_rng(seed, index));
  flight::FlightPipeline pipeline(s);
  flight::Replanner replanner(s, options.clock);
  PlanExchange exchange;
  sim::TrialResult result;
  result.dry = options.dry;
  result.forecasts = scoring::ForecastScorer(s.passage_height);
  sim::FaultInjection fault(sc.fault, options.link_loss);
  WorldRadio radio(world, pipeline, options.recording, result.forecasts, fault);
  // In simulation an exception is a bug to see, not a failsafe to fly: the tasks act on it as
  // in the daemon, and the trial then fails with its text (below).
  FirstException exceptions;
  ControlTask control(pipeline, exchange, radio, nullptr, nullptr, &exceptions);
  PlannerTask planner(replanner, exchange, options.compute_delay, s.control_period, &exceptions);
  // What the daemon's radio thread does, per 1 ms step ...
  flight::PoseStream poses(options.pose_stream);
  // ... and what its link sets at connect: the Kalman filter, which fuses the poses.
  if (options.pose_stream.enabled)
    world.vehicle_firmware().select_estimator(static_cast<int>(firmware::Estimator::kKalman));
  VirtualScheduler scheduler;
  scheduler.add(control);  // the order of a tick: control first, then the planner
  scheduler.add(planner);

  result.index = index;
  result.draw = world.draw();
  double end = kMaxTrial;
  bool armed = false, airborne = false;
  double t = 0.0;
  bool was_on_ground = true;
  double falling = 0.0;          // m/s, the plant's vertical velocity a step before
  double touchdown_speed = 0.0;  // m/s, the fastest touchdown once the fault began
  for (long step = 1;; ++step) {
    t = static_cast<double>(step) * sim::CrazyfliePlant::kPhysicsDt;
    world.advance(
        t,
        [&](const flight::MocapFrame& frame) {
          if (fault.mocap_blocked(t)) return;  // as if the cameras had lost the quad and the hoop
          pipeline.on_mocap(frame);
          poses.on_frame(frame);
        },
        [&] {
          if (const auto pose = poses.due(t); pose && !fault.link_cut(t)) world.send_pose(t, *pose);
          // What the daemon's link would report: the simulated link knows no battery (as sim://)
          // unless the scenario makes it report a low one.
          flight::VehicleHealth health;
          health.link_alive = !fault.link_reported_down(t);
          if (fault.battery_low(t)) health.battery_v = fault.battery_v();
          pipeline.on_vehicle(health);

          // The operator: arm and take off once (a trial that lands on a failsafe stays down),
          // trigger once hovering, and throw the hoop sim.throw_delay later.
          if (!armed && t >= kArmAt && pipeline.command(trial::Event::kArm)) {
            armed = true;
            (void)pipeline.command(trial::Event::kTakeoff);
          }
          scheduler.run_due(t);
          if (pipeline.state() == trial::State::kHovering && !world.thrown()) {
            (void)pipeline.command(trial::Event::kTrigger, options.dry);
            const double release = t + options.throw_delay;
            world.throw_hoop_at(release);
            fault.schedule(release);
          }
        });
    if (world.hoop()) result.forecasts.hoop(t, world.hoop()->centre(t));
    // The dash and the goal hover after it; not a landing, which goes to the floor by design.
    if (trial::is_trial_flight(pipeline.state())) {
      result.lowest_height = std::min(result.lowest_height, world.plant().position()[2]);
    }

    const sim::CrossingScorer& scorer = world.scorer();
    if (scorer.crossed() && end == kMaxTrial) end = scorer.score().time + kAfterCrossing;
    if (world.hoop() && t > world.hoop_down() + 0.2 && end == kMaxTrial) end = t;
    // How hard the vehicle comes down once a fault began: the speed of its last step in the air.
    if (fault.begun(t) && !was_on_ground && world.plant().on_ground()) {
      touchdown_speed = std::max(touchdown_speed, -falling);
    }
    was_on_ground = world.plant().on_ground();
    falling = world.plant().velocity().z();
    // Touching the floor in flight once it has left it, other than by landing, is a crash.
    airborne = airborne || !world.plant().on_ground();
    if (airborne && trial::is_flying(pipeline.state()) && !trial::is_descending(pipeline.state()) &&
        world.plant().on_ground()) {
      result.crashed = true;
      end = std::min(end, t);
    }
    // A trial with a fault goes on until its failsafe has brought the vehicle down and it is
    // on the floor (or the window closes on a flight that went on).
    const bool failsafe_pending =
        fault.begun(t) && !result.crashed &&
        (trial::is_flying(pipeline.state()) || !world.plant().on_ground()) &&
        t < fault.begins() + kFailsafeWindow;
    if (t >= end && !failsafe_pending) break;
  }
  if (exceptions.seen) {
    throw std::runtime_error("trial " + std::to_string(index) + ": an exception in the " +
                             exceptions.text);
  }

  result.score = world.scorer().score();
  const flight::PipelineStats& stats = pipeline.stats();
  result.replans = stats.replans;
  result.t_wp = stats.t_wp;
  result.solve_ms = stats.solve_ms;
  result.release_time = world.thrown() && world.hoop() ? world.release_time() : 0.0;
  result.simulated_seconds = t;
  result.final_state = pipeline.state();
  result.failsafe.injected = sc.fault.kind;
  result.failsafe.raised = stats.last_fault;
  if (fault.begun(t)) {
    result.failsafe.at = fault.begins();
    result.failsafe.outcome =
        sim::classify(pipeline.state(), result.crashed, touchdown_speed, stats.last_fault);
  }
  return result;
}

}  // namespace hoop::daemon
