#include "core/flight/flight_pipeline.hpp"

#include <algorithm>
#include <cmath>

#include "core/firmware/thrust_map.hpp"

namespace hoop::flight {

namespace {

using trial::Event;
using trial::State;

Vec3 vec3(const Eigen::Vector3d& v) {
  return {v[0], v[1], v[2]};
}

const PipelineSettings& checked(const PipelineSettings& s) {
  check_settings(s);
  return s;
}

// Settled: the quad's fitted position (kMotionWindow) within this of the hover point, its
// fitted speed below this, for this long. On the fit, not the observer: the observer's speed
// under 1 mm of mocap noise reads about 0.15 m/s still, and no take-off ever settled; the
// fit's noise at 3 mm is under 1 mm and 0.01 m/s per axis.
constexpr double kSettledDistance = 0.05;  // m
constexpr double kSettledSpeed = 0.1;      // m/s
constexpr double kSettledFor = 0.3;        // s
// The thrust scale (estimation/thrust_scale.hpp): a 0.4 s filter, slower than the loop's
// response but settled within the second of hover before a throw; a ratio outside 0.7-1.4 is
// not a battery or a payload but a fault the scale must not hide.
constexpr double kScaleTimeConstant = 0.4;  // s
constexpr double kScaleLowest = 0.7;
constexpr double kScaleHighest = 1.4;
constexpr double kGoalSettleFor = 1.0;  // s at the goal after the plan ends
// No new quad sample for this long (six frames at 120 Hz, whatever the mocap's latency): the
// loop coasts. Feedback on a position that no longer moves chased the plan's reference to a
// 60° tilt within the 0.25 s a stall is ridden out (the fault harness's mocap cut in Tracking
// left at 1.9 m/s with nothing to brake by). Coasting, the plan's feed-forward is flown with
// the tracking error held at its last measured value: the vehicle does what the plan expects,
// and the plan's velocity is what the vehicle is believed to have.
constexpr double kCoastAfter = 0.05;    // s
constexpr double kLandedHeight = 0.06;  // m
constexpr double kFellAbove = 0.3;      // m of landing still to go: on the floor, it fell
// m: a quad this near its reference when a landing begins followed it, and the landing brakes
// the reference's motion (ReferenceGenerator::land); farther, it starts from still. Tracking
// errors in flight are a few centimetres (docs/performance.md).
constexpr double kLandingFollowedWithin = 0.3;
// Take-off: after this long, a vehicle that has not risen this far does not respond to thrust
// (locked by its firmware, a flat battery, held down).
constexpr double kRespondWithin = 3.0;  // s
constexpr double kRespondRise = 0.05;   // m

}  // namespace

FlightPipeline::FlightPipeline(const PipelineSettings& s)
    : settings_(checked(s)),
      thrust_limit_(s.thrust_map.collective_max()),
      commander_({s.failsafe,
                  {s.battery_arm_min, s.thrust_map.path()},
                  s.battery_land,
                  s.geofence_min,
                  s.geofence_max},
                 *this),
      estimator_({s.observer_cutoff_hz, s.observer_max_gap, s.mocap_stale, s.vehicle.gravity}),
      thrust_scale_(kScaleTimeConstant, kScaleLowest, kScaleHighest),
      controller_(s.tracking, thrust_limit_, s.vehicle.thrust_min),
      schedule_(s.replan_period, s.control_period, s.commit_after_replans, s.commit_window),
      references_(s.start, s.vehicle.hover_thrust(), s.tracking.lookahead,
                  s.tracking.feedforward_lookahead),
      flying_(s.planner.knots),
      reckoning_(s.vehicle.mass, s.vehicle.gravity, s.vehicle.drag) {}

Result<State, trial::Refusal> FlightPipeline::command(Event e, bool dry) {
  if (dry && e != Event::kTrigger) {
    return trial::Refusal{state(), e, "only a trigger can be a dry run"};
  }
  const auto next = commander_.command(e, arming_facts());
  sync_faults();
  if (next && e == Event::kTrigger) stats_.dry = dry;
  return next;
}

void FlightPipeline::sync_faults() {
  stats_.faults = commander_.faults();
  stats_.last_fault = commander_.last_fault();
}

bool FlightPipeline::quad_on_ground() const {
  return estimator_.quad_position().has_sample() &&
         estimator_.quad_position().value()[2] < kGroundHeight;
}

Startup FlightPipeline::start_up(double t) {
  if (startup_ != Startup::kWaiting) return startup_;
  if (startup_since_ < 0.0) startup_since_ = t;
  StartupFacts f{t - startup_since_, estimator_.quad_fresh(t), quad_on_ground(),
                 commander_.vehicle().link_alive};
  Startup s = startup_verdict(f, settings_.startup_hold);
  if (s == Startup::kInTheAir && !take_over(t)) {
    f.quad_fresh = false;  // not taken (an operator's command got there first): as unknown
    s = startup_verdict(f, settings_.startup_hold);
  }
  startup_ = s;
  return s;
}

Result<State, trial::Refusal> FlightPipeline::take_over(double t) {
  if (!estimator_.quad_fresh(t) || quad_on_ground()) {
    return trial::Refusal{state(), Event::kTakeOver, "the quad is not known to be in the air"};
  }
  controller_.reset();
  return event(Event::kTakeOver);
}

ArmingFacts FlightPipeline::arming_facts() const {
  ArmingFacts f;
  // Now is the last tick or the newest quad sample, whichever is later: before the first tick
  // the frames are all the time there is.
  const double now = std::max(last_tick_, estimator_.quad_position().last_time());
  // Tracked and fresh: observers that were valid when mocap stopped stay valid.
  f.quad_tracked = estimator_.quad_tracked() && estimator_.quad_fresh(now);
  f.quad_on_ground = quad_on_ground();
  f.hoop_tracked = estimator_.hoop_seen(now);
  f.vehicle = commander_.vehicle();
  return f;
}

Result<State, trial::Refusal> FlightPipeline::fault(Fault why) {
  const auto next = commander_.raise(why);
  sync_faults();
  return next;
}

void FlightPipeline::enter(State from, State to) {
  switch (to) {
    case State::kTakingOff:
      references_.take_off(estimator_.quad_position().value(), settings_.start);
      controller_.reset();
      // Each flight learns its own scale: the last one's battery and payload are not this one's.
      thrust_scale_.reset();
      stats_.thrust_scale = thrust_scale_.scale();
      controller_.set_thrust_limit(thrust_limit_);
      break;
    case State::kTracking:
      stats_.replans = 0;
      stats_.failed_replans = 0;
      stats_.solve_ms.fill(0.0);
      stats_.planner_busy = 0;
      flying_.valid = false;
      request_.reset();
      schedule_.start(last_tick_);
      break;
    case State::kWaitingForThrow:
      waiting_since_ = -1.0;  // the next tick stamps it
      break;
    case State::kHovering:
      settled_since_ = -1.0;
      if (from == State::kGoalHover && !stats_.dry) references_.hold(settings_.goal);
      stats_.dry = false;  // a trial, dry or not, ends here
      break;
    case State::kGoalHover:
      goal_reached_at_ = -1.0;
      break;
    case State::kLanding: {
      // The landing brakes the motion the quad was asked for, the reference's velocity, not
      // the estimate's: one reordered frame made the estimate 4.7 m/s against 2.7 m/s flown,
      // and a landing that brakes from 4.7 m/s carries the quad out of the geofence. A quad
      // far from its reference did not follow it (a take-off that got no response, a
      // vehicle held): there is no motion of the reference's to brake.
      const control::Reference before =
          references_.at(from, last_tick_, flying_, settings_.goal, stats_.dry);
      const bool seen = estimator_.quad_position().has_sample();
      const Eigen::Vector3d here =
          seen ? estimator_.quad_position().value() : references_.hold_point();
      const bool followed = seen && (here - before.position).norm() < kLandingFollowedWithin;
      stats_.dry = false;
      landing_floor_at_ = -1.0;
      references_.land(here, followed ? before.velocity : Eigen::Vector3d::Zero());
      break;
    }
    case State::kBlindDescent:
      stats_.blind_since = -1.0;  // the next tick stamps it
      blind_ = plan_blind_descent(
          settings_.blind_descent,
          {reckoning_.position()[2], reckoning_.velocity(), reckoning_.euler()[2],
           reckoning_.euler()[0], reckoning_.euler()[1], used_hover_thrust(),
           settings_.vehicle.hover_thrust(), settings_.vehicle.gravity,
           settings_.vehicle.drag.z() / settings_.vehicle.mass,
           settings_.vehicle.drag.head<2>().mean() / settings_.vehicle.mass});
      break;
    default:
      break;
  }
  if (to != State::kBlindDescent) stats_.blind_since = -1.0;
}

bool FlightPipeline::coasting(double t) const {
  return coast_.seen_at >= 0.0 && t - coast_.seen_at > kCoastAfter;
}

double FlightPipeline::used_hover_thrust() const {
  // In the loop's nominal newtons, so against its limit: the cap over the learned scale.
  return std::clamp(settings_.vehicle.hover_thrust() + controller_.integral(), 0.0,
                    controller_.thrust_limit());
}

MocapEstimator::Taken FlightPipeline::on_mocap(const MocapFrame& f) {
  const MocapEstimator::Taken taken = estimator_.on_mocap(f);
  stats_.outliers = estimator_.outliers();
  return taken;
}

void FlightPipeline::request_replan(double t) {
  if (schedule_.awaiting()) {
    ++stats_.planner_busy;  // the planner has not answered the last one: skip this slot
    return;
  }
  // A reset or stale observer knows no velocity: better the last plan than one for a hoop
  // that seems to hang in the air.
  if (!estimator_.hoop_fresh(t)) {
    ++stats_.failed_replans;
    apply_commit_rule(t);
    return;
  }
  request_ =
      PlanRequest{t,
                  estimator_.quad_state(t),
                  {estimator_.hoop_motion().last_time(), estimator_.hoop_motion().position(),
                   estimator_.hoop_motion().velocity(), estimator_.hoop_normal()},
                  stats_.replans == 0,
                  // A weak vehicle (scale above 1) reaches the power path's cap at a lower nominal
                  // thrust: the plan must not count on thrust it does not have, and keeps the loop
                  // the same share of headroom below the cap as on the nominal vehicle.
                  settings_.vehicle.thrust_max / std::max(1.0, thrust_scale_.scale())};
}

std::optional<PlanRequest> FlightPipeline::take_plan_request() {
  std::optional<PlanRequest> r;
  r.swap(request_);
  if (r) schedule_.asked();
  return r;
}

void FlightPipeline::deliver(const PlanOutcome& o, const slq::Plan& plan) {
  schedule_.answered();
  if (state() != State::kTracking || !schedule_.current(o.requested_at)) return;
  if (o.status != PlanStatus::kSolved) {
    // The solver refuses non-finite inputs and rollouts that diverge (from aggressive states
    // a warm start can). With a plan still to fly, keep flying it; with none, it is a fault
    // (docs/design.md: a failed plan). A hoop that will not come down through the passage height
    // is not a fault: the next observation may say otherwise.
    ++stats_.failed_replans;
    if (o.status == PlanStatus::kRefused && !flying_.valid) {
      (void)fault(Fault::kPlanRefused);
      return;
    }
    apply_commit_rule(o.requested_at);
    return;
  }
  flying_ = plan;  // same sizes: the vectors' storage is reused, nothing allocated
  ++plans_;
  waypoint_.emplace(o.waypoint);
  stats_.t_wp = o.waypoint.t_wp;
  // What this plan predicts at its crossing, once per plan rather than once per tick.
  predicted_centre_ = vec3(slq::ProjectileWaypoint::centre(o.waypoint, o.waypoint.t_wp));
  stats_.last_solve_ms = static_cast<double>(o.solve_ns) * 1e-6;
  if (stats_.replans < PipelineStats::kMaxSolves) {
    stats_.solve_ms[static_cast<std::size_t>(stats_.replans)] = stats_.last_solve_ms;
  }
  ++stats_.replans;
  apply_commit_rule(o.requested_at);
}

// `t`: when the last replan was asked for (not when its answer came).
void FlightPipeline::apply_commit_rule(double t) {
  if (schedule_.commit_due(stats_.replans, stats_.t_wp, t)) (void)event(Event::kCommit);
}

// Replans on the schedule and commits by the rule; the crossing passes at t_wp.
void FlightPipeline::track(double t) {
  if (schedule_.due(t)) request_replan(t);
  if (stats_.replans > 0 && ReplanSchedule::passed(stats_.t_wp, t)) (void)event(Event::kPassed);
}

control::AttitudeCommand FlightPipeline::tick(double t) {
  record_.quad_position = record_.quad_velocity = record_.quad_euler = kUnknown;
  record_.reference_position = record_.reference_velocity = kUnknown;
  record_.coasting = false;
  const control::AttitudeCommand c = step(t);
  flown_ = c;
  flown_.thrust /= thrust_scale_.scale();
  sync_faults();
  record(t, c);
  return c;
}

void FlightPipeline::record(double t, const control::AttitudeCommand& c) {
  TickRecord& r = record_;
  r.t = t;
  r.hoop_position =
      estimator_.hoop_motion().valid() ? vec3(estimator_.hoop_motion().position()) : kUnknown;
  r.hoop_velocity =
      estimator_.hoop_motion().valid() ? vec3(estimator_.hoop_motion().velocity()) : kUnknown;
  // The plan in flight and what it aimed at; none between trials (the last trial's waypoint is
  // kept for the status, not for this trial's rows).
  const bool planned = flying_.valid && waypoint_;
  r.plan = flying_.valid ? plans_ : 0;
  r.t_wp = planned ? stats_.t_wp : NAN;
  r.predicted_centre = planned ? predicted_centre_ : kUnknown;
  r.replans = stats_.replans;
  r.command = c;
  r.thrust_scale = thrust_scale_.scale();
  r.link_alive = commander_.vehicle().link_alive;
  r.battery_v = commander_.vehicle().battery_v;
  r.last_fault = commander_.last_fault();
  r.outliers = estimator_.outliers();
}

control::AttitudeCommand FlightPipeline::step(double t) {
  // Ticks need not be evenly spaced (the real-time daemon ticks on each mocap frame, with the
  // control period as the longest wait): the loop integrates over the time that passed.
  const double since = t - last_tick_;
  tick_dt_ =
      since > 0.0 && since <= 2.0 * settings_.control_period ? since : settings_.control_period;
  last_tick_ = t;
  if (estimator_.quad_position().last_time() != coast_.sample_time) {
    coast_.sample_time = estimator_.quad_position().last_time();
    coast_.seen_at = t;
    // From the sample as captured, carried over its latency like any other gap.
    reckoning_.reset(estimator_.quad_state(coast_.sample_time));
    reckoning_.advance(flown_, std::clamp(t - coast_.sample_time, 0.0, settings_.mocap_stale),
                       used_hover_thrust());
  } else {
    // The time that passed, not the loop's period: a stalled tick flew the last command as long.
    reckoning_.advance(flown_, std::clamp(since, 0.0, settings_.mocap_stale), used_hover_thrust());
  }
  commander_.check_failsafes({estimator_.quad_fresh(t), estimator_.quad_position().value()});
  references_.stamp(state(), t);
  if (state() == State::kBlindDescent && stats_.blind_since < 0.0) stats_.blind_since = t;

  // Still or not by the fit; an empty fit (just after a gap) is not still.
  const Eigen::Vector3d p = estimator_.quad_motion().valid() ? estimator_.quad_motion().position()
                                                             : estimator_.quad_position().value();
  const double speed =
      estimator_.quad_motion().valid() ? estimator_.quad_motion().velocity().norm() : 1e9;
  switch (state()) {
    case State::kTakingOff:
      if ((p - references_.hold_point()).norm() < kSettledDistance && speed < kSettledSpeed) {
        if (settled_since_ < 0.0) settled_since_ = t;
        if (t - settled_since_ >= kSettledFor) (void)event(Event::kReachedHover);
      } else {
        settled_since_ = -1.0;
      }
      if (state() != State::kTakingOff) break;
      if (t - references_.takeoff_started() >= kRespondWithin &&
          p[2] - references_.takeoff_from()[2] < kRespondRise) {
        (void)fault(Fault::kNoResponse);
      } else if (t - references_.takeoff_started() >
                 settings_.takeoff_timeout + references_.takeoff_duration()) {
        (void)fault(Fault::kTakeoffTimeout);
      }
      break;
    case State::kWaitingForThrow:
      if (waiting_since_ < 0.0) waiting_since_ = t;
      if (estimator_.hoop_motion().valid() &&
          estimator_.hoop_motion().position()[2] > settings_.start_threshold &&
          estimator_.hoop_motion().velocity()[2] > 0.0) {
        (void)event(Event::kThrowDetected);
        track(t);  // the first request now, not a tick later
      } else if (t - waiting_since_ > settings_.throw_timeout) {
        (void)event(Event::kThrowTimeout);
      }
      break;
    case State::kTracking:
      track(t);
      break;
    case State::kCommitted:
      if (ReplanSchedule::passed(stats_.t_wp, t)) (void)event(Event::kPassed);
      break;
    case State::kGoalHover:
      if (!flying_.valid || t > flying_.time(flying_.knots())) {
        if (goal_reached_at_ < 0.0) goal_reached_at_ = t;
        if (t - goal_reached_at_ > kGoalSettleFor) (void)event(Event::kTrialComplete);
      }
      break;
    case State::kLanding:
      if (p[2] < kLandedHeight && speed < kSettledSpeed) {
        // On the floor while the landing's reference was still well above it: the vehicle
        // came down by itself (its link lost, its own watchdog, a crash), not by this landing.
        if (references_.landing_height(t) > kFellAbove) commander_.record(Fault::kFell);
        (void)event(Event::kLanded);
      } else if (references_.landing_height(t) <= 0.0) {
        // The reference is at the floor and the quad is not down: it stands on something
        // above the floor, or is held, with its motors pushing. Past the timeout they stop.
        if (landing_floor_at_ < 0.0) landing_floor_at_ = t;
        if (t - landing_floor_at_ > settings_.landing_timeout) {
          (void)commander_.stop(Fault::kLandingTimeout);
          sync_faults();
        }
      }
      break;
    case State::kBlindDescent: {
      const BlindCommand blind =
          blind_descent(settings_.blind_descent, blind_, t - stats_.blind_since);
      if (blind.done) {
        (void)fault(Fault::kBlindDescentEnded);
        break;
      }
      return send(blind.command);
    }
    default:
      break;
  }

  if (!trial::is_flying(state())) {
    controller_.reset();
    return control::AttitudeCommand{};  // zero thrust: motors off, and the thrust lock released
  }
  control::Measurement m;
  const model::State x = estimator_.quad_state(t);
  const control::Reference r = references_.at(state(), t, flying_, settings_.goal, stats_.dry);
  m.euler = x.segment<3>(model::kEuler);
  if (coasting(t)) {
    m.position = r.position + coast_.position_error;
    m.velocity = r.velocity + coast_.velocity_error;
    ++stats_.coasted_ticks;
  } else {
    m.position = x.segment<3>(model::kPos);
    m.velocity = x.segment<3>(model::kVel);
    if (coast_.seen_at == t) {  // the error as a new sample shows it, not as extrapolated
      coast_.position_error = m.position - r.position;
      coast_.velocity_error = m.velocity - r.velocity;
    }
  }
  record_.quad_position = vec3(m.position);
  record_.quad_velocity = vec3(m.velocity);
  record_.quad_euler = vec3(m.euler);
  record_.coasting = coasting(t);
  record_.reference_position = vec3(r.position);
  record_.reference_velocity = vec3(r.velocity);
  // The trial's flight keeps the thrust floor; a take-off and a landing, slow and near hover,
  // keep the whole range (with the floor a take-off stopped by SIGTERM overshot 5 cm more and
  // touched down at 0.7 m/s instead of 0.5).
  controller_.set_thrust_floor(trial::is_trial_flight(state()) ? settings_.vehicle.thrust_min
                                                               : 0.0);
  controller_.set_floor_guard(trial::is_trial_flight(state())
                                  ? control::FloorGuard::floor_over(settings_.geofence_min[2])
                                  : NAN,
                              settings_.vehicle.hover_thrust(), settings_.vehicle.gravity);
  const control::AttitudeCommand c = controller_.update(m, r, tick_dt_);
  if (learning_thrust(t)) {
    const double sent =
        thrust_scale_.scale() * c.thrust * std::cos(m.euler[0]) * std::cos(m.euler[1]);
    // What the scale learns it takes over from the altitude integral, with the thrust sent
    // unchanged: the integral drains into the scale at the filter's rate instead of lingering.
    // Left to unwind on its own, the integral a take-off wound up against the nominal scale
    // outlived the hover: a vehicle 15 % stronger than nominal started its dash 4 cm low with
    // the integral still taking thrust away, and climbed short (a 0.8 m climb, 400 trials:
    // 82.5 → 92.8 % clean; vehicle_mismatch.yaml, 1000: 99.4 → 99.9 %, 6.4 → 4.3 cm).
    const double hover = settings_.vehicle.hover_thrust();
    const double before = thrust_scale_.scale();
    thrust_scale_.update(tick_dt_, sent, hover);
    controller_.set_integral(before / thrust_scale_.scale() * (hover + controller_.integral()) -
                             hover);
    stats_.thrust_scale = thrust_scale_.scale();
    controller_.set_thrust_limit(thrust_limit_ / thrust_scale_.scale());
  }
  return send(c);
}

// Hovering, waiting for the throw, settling at the end of a take-off or at the goal after the
// plan: thrust holds height there, so what it takes is the vehicle's. Never in a trial (the
// scale is frozen from the throw to the goal) nor on a coasting loop.
bool FlightPipeline::learning_thrust(double t) const {
  if (!*settings_.learn_thrust_scale || coasting(t)) return false;
  switch (state()) {
    case State::kHovering:
    case State::kWaitingForThrow:
      return true;
    case State::kTakingOff:
      return settled_since_ >= 0.0;
    case State::kGoalHover:
      return !stats_.dry && goal_reached_at_ >= 0.0 && t - goal_reached_at_ > kSettledFor;
    default:
      return false;
  }
}

// Every thrust goes out through the learned scale: the nominal newtons of the plan and the
// loop become what the true vehicle needs for them.
control::AttitudeCommand FlightPipeline::send(control::AttitudeCommand c) const {
  c.thrust *= thrust_scale_.scale();
  return c;
}

}  // namespace hoop::flight
