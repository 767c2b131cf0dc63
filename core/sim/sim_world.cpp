#include "core/sim/sim_world.hpp"

#include <algorithm>
#include <cmath>

#include "core/util/check.hpp"

namespace hoop::sim {

namespace {

constexpr double kDeg = M_PI / 180.0;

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

// The draw comes first and in this order: it is what makes a trial reproducible.
TrialDraw draw_trial(const Scenario& sc, const model::QuadParams& vehicle,
                     const RotorParams& rotors, Rng& rng) {
  TrialDraw d;
  d.hoop = draw_throw(sc.hoop.release, vehicle.gravity, rng);
  d.mocap_latency = non_negative(sc.mocap.latency_s.sample(rng));
  d.position_noise = non_negative(sc.mocap.position_noise.sample(rng));
  d.attitude_noise_deg = non_negative(sc.mocap.attitude_noise_deg.sample(rng));
  d.radio_latency = non_negative(sc.radio.latency_s.sample(rng));
  d.vehicle = draw_vehicle_truth(sc.vehicle, vehicle, rotors, rng);
  return d;
}

FlyingHoop in_hand(const TrialDraw& d, double radius) {
  return FlyingHoop(HoopThrow{d.hoop.position, Eigen::Vector3d::Zero(), d.hoop.yaw,
                              Eigen::Vector3d::Zero(), d.hoop.apex_height},
                    radius, 0.0);
}

firmware::FirmwareSettings firmware_of(const VehicleTruth& truth) {
  firmware::FirmwareSettings s;
  s.release = truth.release;
  return s;
}

}  // namespace

Rng trial_rng(std::uint64_t seed, int index) {
  std::seed_seq seq{seed, static_cast<std::uint64_t>(index), std::uint64_t{0x686f6f70}};
  return Rng(seq);
}

SimWorld::SimWorld(const Scenario& sc, const model::QuadParams& vehicle, const RotorParams& rotors,
                   Rng rng)
    : sc_(sc),
      rng_(std::move(rng)),
      draw_(draw_trial(sc, vehicle, rotors, rng_)),
      plant_(draw_.vehicle.body, draw_.vehicle.rotors, firmware_of(draw_.vehicle)),
      scorer_(sc.hoop.radius, sc.hoop.tube_radius, sc.quad.radius),
      held_(in_hand(draw_, sc.hoop.radius)),
      gravity_(vehicle.gravity) {
  // On the floor below the hover point: the vehicle takes off, as in a lab.
  plant_.reset({sc.quad.start.x(), sc.quad.start.y(), 0.0}, 0.0, draw_.vehicle.battery_charge);
}

void SimWorld::step(double t) {
  // A driver whose clock went back (or a NaN) would replay physics out of order.
  HOOP_CHECK(t >= stepped_to_,
             "the world stepped to t = " << t << " s after " << stepped_to_ << " s");
  stepped_to_ = t;
  while (!radio_.empty() && radio_.front().at <= t + 1e-12) {
    plant_.receive(radio_.front().setpoint);
    radio_.pop_front();
  }
  while (!poses_.empty() && poses_.front().at <= t + 1e-12) {
    plant_.receive_pose(poses_.front().pose);
    poses_.pop_front();
  }
  plant_.advance_to(t);
  if (hoop_ && t < hoop_down_) {
    scorer_.update(t, plant_.position(), hoop_->centre(t), hoop_->normal(t));
  }

  // Cameras: a frame per period, each body dropped on its own, more often up high.
  const double frame_period = 1.0 / sc_.mocap.rate_hz;
  const double attitude_noise = draw_.attitude_noise_deg * kDeg;
  while (static_cast<double>(next_frame_) * frame_period <= t + 1e-12) {
    const double tc = static_cast<double>(next_frame_++) * frame_period;
    const FlyingHoop& h = hoop_ ? *hoop_ : held_;
    const double th = std::min(tc, hoop_down_);
    auto dropped = [&](double z) {
      const double p = z > sc_.mocap.degraded_above ? sc_.mocap.degraded_dropout_probability
                                                    : sc_.mocap.dropout_probability;
      return chance_(rng_) < p;
    };
    flight::MocapFrame f;
    f.capture_time = tc;
    // The cameras see the marker body, whose origin is off the centre of mass.
    const Eigen::Vector3d markers =
        plant_.position() + plant_.attitude() * draw_.vehicle.marker_offset;
    f.quad = observe(!dropped(markers[2]), markers, plant_.attitude(), draw_.position_noise,
                     attitude_noise, rng_);
    const Eigen::Vector3d hc = h.centre(th);
    f.hoop =
        observe(!dropped(hc[2]), hc, h.attitude(th), draw_.position_noise, attitude_noise, rng_);
    mocap_.push_back({tc + draw_.mocap_latency, f});
  }
}

std::optional<flight::MocapFrame> SimWorld::arrived_frame(double t) {
  if (mocap_.empty() || mocap_.front().at > t + 1e-12) return std::nullopt;
  const flight::MocapFrame f = mocap_.front().frame;
  mocap_.pop_front();
  return f;
}

void SimWorld::send(double t, const firmware::LegacySetpoint& setpoint) {
  if (chance_(rng_) >= sc_.radio.loss_probability) {
    radio_.push_back({t + draw_.radio_latency, setpoint});
  }
}

void SimWorld::send_pose(double t, const firmware::ExternalPose& pose) {
  if (chance_(rng_) >= sc_.radio.loss_probability) {
    poses_.push_back({t + draw_.radio_latency, pose});
  }
}

void SimWorld::throw_hoop_at(double t) {
  if (release_ < 0.0) release_ = t;
}

void SimWorld::finish_step(double t) {
  if (release_ > 0.0 && !hoop_ && t >= release_) {
    hoop_.emplace(draw_.hoop, sc_.hoop.radius, gravity_, release_);
    hoop_down_ = hoop_->landing_time();
  }
}

}  // namespace hoop::sim
