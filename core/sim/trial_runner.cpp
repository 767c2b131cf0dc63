#include "core/sim/trial_runner.hpp"

#include <cmath>
#include <deque>

namespace hoop::sim {

namespace {

constexpr double kDeg = M_PI / 180.0;
constexpr double kSettleBeforeThrow = 0.5;  // s of hovering before the hoop is thrown
constexpr double kAfterCrossing = 1.0;      // s flown after the crossing
constexpr double kMaxTrial = 20.0;          // s, whatever happens

struct Delivery {
  double at;
  flight::MocapFrame frame;
};
struct Radioed {
  double at;
  control::LegacySetpoint setpoint;
};

double non_negative(double x) {
  return x > 0.0 ? x : 0.0;
}

flight::BodyPose observe(bool visible, const Eigen::Vector3d& p, const Eigen::Quaterniond& q,
                         double position_noise, double attitude_noise, Rng& rng) {
  flight::BodyPose pose;
  pose.valid = visible;
  if (!visible) return pose;
  std::normal_distribution<double> unit(0.0, 1.0);
  pose.position = p + position_noise * Eigen::Vector3d(unit(rng), unit(rng), unit(rng));
  const Eigen::Vector3d tilt = attitude_noise * Eigen::Vector3d(unit(rng), unit(rng), unit(rng));
  const double angle = tilt.norm();
  pose.attitude = angle > 0.0 ? q * Eigen::Quaterniond(Eigen::AngleAxisd(angle, tilt / angle)) : q;
  return pose;
}

// A new flying plan, and the true paths, every control tick.
void record(TrialRecording& rec, const flight::FlightPipeline& pipeline, double& plan_t0, double t,
            const Eigen::Vector3d& quad, const std::optional<FlyingHoop>& hoop) {
  rec.quad.push_back({t, quad});
  if (hoop) rec.hoop.push_back({t, hoop->centre(t)});
  const slq::Plan& plan = pipeline.flying_plan();
  if (!plan.valid || plan.t0 == plan_t0 || !pipeline.waypoint()) return;
  plan_t0 = plan.t0;
  ReplanRecord r;
  r.t = t;
  r.t_wp = pipeline.waypoint()->crossing_time();
  r.predicted_hoop = pipeline.waypoint()->at(r.t_wp).segment<3>(model::kPos);
  for (int k = 0; k <= plan.knots(); ++k) {
    r.path.push_back(
        {plan.time(k), plan.states[static_cast<std::size_t>(k)].segment<3>(model::kPos)});
  }
  rec.replans.push_back(std::move(r));
}

}  // namespace

Rng trial_rng(std::uint64_t seed, int index) {
  std::seed_seq seq{seed, static_cast<std::uint64_t>(index), std::uint64_t{0x686f6f70}};
  return Rng(seq);
}

TrialResult run_trial(const Scenario& sc, const flight::PipelineSettings& settings,
                      const RotorParams& rotors, std::uint64_t seed, int index,
                      slq::SlqSolver::Clock clock, TrialRecording* recording) {
  Rng rng = trial_rng(seed, index);
  const double g = settings.vehicle.gravity;
  TrialResult result;
  result.index = index;
  TrialDraw& draw = result.draw;
  draw.hoop = draw_throw(sc.hoop.release, g, rng);
  draw.mocap_latency = non_negative(sc.mocap.latency_s.sample(rng));
  draw.position_noise = non_negative(sc.mocap.position_noise.sample(rng));
  draw.attitude_noise_deg = non_negative(sc.mocap.attitude_noise_deg.sample(rng));
  draw.radio_latency = non_negative(sc.radio.latency_s.sample(rng));

  flight::PipelineSettings s = settings;
  s.start = sc.quad.start;
  s.goal = sc.quad.goal;
  s.start_threshold = sc.task.start_threshold;
  s.passage_height = sc.task.passage_height;
  flight::FlightPipeline pipeline(s, clock);
  CrazyfliePlant plant(s.vehicle, rotors);
  plant.reset(sc.quad.start);
  CrossingScorer scorer(sc.hoop.radius, sc.hoop.tube_radius, sc.quad.radius);

  std::uniform_real_distribution<double> chance(0.0, 1.0);
  std::deque<Delivery> mocap;
  std::deque<Radioed> radio;
  const double frame_period = 1.0 / sc.mocap.rate_hz;
  const double attitude_noise = draw.attitude_noise_deg * kDeg;
  long next_frame = 0, next_tick = 0;
  double release = -1.0, end = kMaxTrial, hoop_down = kMaxTrial;
  std::optional<FlyingHoop> hoop;
  const FlyingHoop held(HoopThrow{draw.hoop.position, Eigen::Vector3d::Zero(), draw.hoop.yaw,
                                  Eigen::Vector3d::Zero(), draw.hoop.apex_height},
                        sc.hoop.radius, 0.0);
  constexpr double kArmAt = 0.1;  // s: mocap has been flowing for a while
  bool armed = false;
  double flying_plan_t0 = -1.0;

  for (long step = 1;; ++step) {
    const double t = static_cast<double>(step) * CrazyfliePlant::kPhysicsDt;
    while (!radio.empty() && radio.front().at <= t + 1e-12) {
      plant.receive(radio.front().setpoint);
      radio.pop_front();
    }
    plant.advance_to(t);
    const bool flying_hoop = hoop.has_value() && t < hoop_down;
    if (flying_hoop) scorer.update(t, plant.position(), hoop->centre(t), hoop->normal(t));

    // Cameras: a frame per period, each body dropped on its own, more often up high.
    while (static_cast<double>(next_frame) * frame_period <= t + 1e-12) {
      const double tc = static_cast<double>(next_frame++) * frame_period;
      const FlyingHoop& h = hoop ? *hoop : held;
      const Eigen::Vector3d hc = h.centre(std::min(tc, hoop_down));
      auto dropped = [&](double z) {
        const double p = z > sc.mocap.degraded_above ? sc.mocap.degraded_dropout_probability
                                                     : sc.mocap.dropout_probability;
        return chance(rng) < p;
      };
      flight::MocapFrame f;
      f.capture_time = tc;
      f.quad = observe(!dropped(plant.position()[2]), plant.position(), plant.attitude(),
                       draw.position_noise, attitude_noise, rng);
      f.hoop = observe(!dropped(hc[2]), hc, h.attitude(std::min(tc, hoop_down)),
                       draw.position_noise, attitude_noise, rng);
      mocap.push_back({tc + draw.mocap_latency, f});
    }
    while (!mocap.empty() && mocap.front().at <= t + 1e-12) {
      pipeline.on_mocap(mocap.front().frame);
      mocap.pop_front();
    }

    if (static_cast<double>(next_tick) * s.control_period <= t + 1e-12) {
      ++next_tick;
      if (!armed && t >= kArmAt && pipeline.command(trial::Event::kArm)) {
        armed = true;  // once: a trial that lands on a failsafe stays down
        (void)pipeline.command(trial::Event::kTakeoff);
      }
      const control::LegacySetpoint sp = pipeline.tick(t);
      if (chance(rng) >= sc.radio.loss_probability) radio.push_back({t + draw.radio_latency, sp});
      if (recording) record(*recording, pipeline, flying_plan_t0, t, plant.position(), hoop);
      if (pipeline.state() == trial::State::kHovering && release < 0.0) {
        (void)pipeline.command(trial::Event::kTrigger);
        release = t + kSettleBeforeThrow;
      }
    }
    if (release > 0.0 && !hoop && t >= release) {
      hoop.emplace(draw.hoop, sc.hoop.radius, g, release);
      hoop_down = hoop->landing_time();
      result.release_time = release;
    }
    if (scorer.crossed() && end == kMaxTrial) end = scorer.score().time + kAfterCrossing;
    if (hoop && t > hoop_down + 0.2 && end == kMaxTrial) end = t;
    // Touching the floor in flight, other than by landing, is a crash.
    if (trial::is_flying(pipeline.state()) && pipeline.state() != trial::State::kLanding &&
        plant.on_ground() && t > 0.5) {
      result.crashed = true;
      end = std::min(end, t);
    }
    if (t >= end) break;
  }

  result.score = scorer.score();
  const flight::PipelineStats& stats = pipeline.stats();
  result.replans = stats.replans;
  result.t_wp = stats.t_wp;
  result.solve_ms = stats.solve_ms;
  result.simulated_seconds = end;
  result.final_state = pipeline.state();
  return result;
}

}  // namespace hoop::sim
