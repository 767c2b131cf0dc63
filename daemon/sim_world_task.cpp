#include "daemon/sim_world_task.hpp"

#include <time.h>

#include <cmath>

#include "daemon/rt/clock.hpp"

namespace hoop::daemon {

SimWorldTask::SimWorldTask(const sim::Scenario& scenario, const model::QuadParams& vehicle,
                           const sim::RotorParams& rotors, std::uint64_t seed)
    : world_(scenario, vehicle, rotors, sim::trial_rng(seed, 0)) {}

void SimWorldTask::run(double now) {
  if (ended()) return;
  try {
    step(now);
  } catch (...) {
    ended_.store(true, std::memory_order_release);
    throw;  // to the scheduler, which reports it like any task's (run_guarded)
  }
}

void SimWorldTask::step(double now) {
  Sent s;
  while (setpoints_.pop(s)) world_.send(s.t, s.setpoint);
  SentPose p;
  while (poses_.pop(p)) {
    firmware::ExternalPose pose;
    pose.position = {p.position[0], p.position[1], p.position[2]};
    pose.attitude = Eigen::Quaterniond(p.attitude[0], p.attitude[1], p.attitude[2], p.attitude[3]);
    pose.has_attitude = p.has_attitude;
    world_.send_pose(p.t, pose);
  }
  world_.advance(
      now, [&](const flight::MocapFrame& frame) { frames_.push(to_record(frame, 0)); },
      [&] {
        const double at = throw_at_.load(std::memory_order_acquire);
        if (at >= 0.0) world_.throw_hoop_at(at);
      });

  SimTruth t;
  t.t = now;
  t.thrown = world_.thrown();
  t.hoop_down = world_.hoop() && now > world_.hoop_down();
  const sim::Score score = world_.scorer().score();
  t.crossed = score.crossed;
  t.contact = score.contact;
  t.outcome = static_cast<int>(score.outcome);
  t.error = score.error;
  t.crossing_time = score.time;
  truth_.store(t);
}

void SimWorldTask::radio_pose(double t, const firmware::ExternalPose& pose) {
  const Eigen::Vector3d& x = pose.position;
  const Eigen::Quaterniond& q = pose.attitude;
  poses_.push({t, {x.x(), x.y(), x.z()}, {q.w(), q.x(), q.y(), q.z()}, pose.has_attitude});
}

void SimWorldTask::throw_at(double t) {
  if (throw_requested_.exchange(true, std::memory_order_acq_rel)) return;
  throw_at_.store(t, std::memory_order_release);
}

std::optional<flight::MocapFrame> SimMocapSource::receive(double timeout_s) {
  // The world thread has no way to wake this one; a 0.5 ms poll bounds the added latency.
  const std::int64_t give_up = rt::monotonic_ns() + static_cast<std::int64_t>(timeout_s * 1e9);
  FrameRecord frame;
  for (;;) {
    if (world_.take_frame(frame)) {
      frames_.fetch_add(1, std::memory_order_relaxed);
      return from_record(frame);
    }
    if (rt::monotonic_ns() >= give_up) return std::nullopt;
    const timespec nap{0, 500'000};
    nanosleep(&nap, nullptr);
  }
}

void SimVehicleLink::send(double t, const firmware::LegacySetpoint& setpoint) {
  world_.radio(t, setpoint);
  ++sent_;
}

void SimVehicleLink::send_pose(double t, const firmware::ExternalPose& pose) {
  world_.radio_pose(t, pose);
  ++poses_;
}

void SimVehicleLink::send_stop(double t) {
  world_.radio(t, firmware::LegacySetpoint{});  // thrust 0: the motors stop
  ++sent_;
}

io::LinkStatus SimVehicleLink::status(double) const {
  io::LinkStatus s;
  s.alive = true;
  s.quality = NAN;  // the world loses packets, but the link cannot see which
  s.sent = sent_;
  s.poses = poses_;
  return s;
}

}  // namespace hoop::daemon
