#pragma once
// The simulated world in real time (sim:// transports): core/sim's world stepped by a 1 kHz
// task of its own, with the daemon's mocap source and radio link as its only contact. Frames
// leave through one ring (world → ingest thread), setpoints arrive through another (radio
// thread → world), and the simulated thrower throws when the daemon asks it to. The world is
// not the flight software: it stands in for the room, so it may allocate (its queues) while
// the flight threads may not. External poses the radio thread streams (core/flight/pose_stream.hpp)
// go to the world's vehicle through a third ring, as SimWorld::send_pose.

#include <atomic>
#include <cstdint>

#include "core/sim/sim_world.hpp"
#include "daemon/frame_record.hpp"
#include "daemon/rt/latest_value.hpp"
#include "daemon/rt/spsc_ring.hpp"
#include "daemon/rt/task.hpp"
#include "io/mocap_source.hpp"
#include "io/vehicle_link.hpp"

namespace hoop::daemon {

// What the world knows and the daemon does not: the true crossing score (for `hoopctl trial`
// in simulation, beside the daemon's own mocap-based score).
struct SimTruth {
  double t = 0.0;
  bool thrown = false;
  bool hoop_down = false;  // the hoop has landed: the trial's truth is final
  bool crossed = false;
  bool contact = false;
  int outcome = 3;  // sim::Outcome
  double error = 0.0;
  double crossing_time = 0.0;
};

class SimWorldTask final : public Task {
 public:
  static constexpr double kPeriod = 0.001;  // the world's physics step

  // The scenario must outlive the task.
  SimWorldTask(const sim::Scenario& scenario, const model::QuadParams& vehicle,
               const sim::RotorParams& rotors, std::uint64_t seed);
  const char* name() const override { return "world"; }
  double period() const override { return kPeriod; }
  // One physics step's worth of the world. An exception in it (a bug in the simulation) ends
  // the world: the room goes dark, so no frame comes again and the daemon takes its
  // stale-mocap failsafe as it would on hardware. The exception goes on to the scheduler, which
  // catches and reports it as it does any task's (run_guarded), so the process goes on.
  void run(double now) override;
  // The world has stopped on an exception (any thread).
  bool ended() const { return ended_.load(std::memory_order_acquire); }

  // The vehicle's stabilizer.estimator set to the Kalman filter (before the threads start).
  void select_kalman() {
    world_.vehicle_firmware().select_estimator(static_cast<int>(firmware::Estimator::kKalman));
  }
  // The thrower releases the hoop at `t` (once per world: later calls are ignored).
  void throw_at(double t);
  bool thrown() const { return throw_requested_.load(std::memory_order_acquire); }
  SimTruth truth() const { return truth_.load(); }

  // The sim:// transports' ends of the rings.
  bool take_frame(FrameRecord& frame) { return frames_.pop(frame); }
  void radio(double t, const firmware::LegacySetpoint& setpoint) { setpoints_.push({t, setpoint}); }
  void radio_pose(double t, const firmware::ExternalPose& pose);
  std::uint64_t poses_dropped() const { return poses_.dropped(); }
  std::uint64_t frames_dropped() const { return frames_.dropped(); }

 private:
  void step(double now);

  struct Sent {
    double t;
    firmware::LegacySetpoint setpoint;
  };
  // The ring's plain words for a firmware::ExternalPose (Eigen's types are not, formally).
  struct SentPose {
    double t;
    double position[3];
    double attitude[4];  // w x y z
    bool has_attitude;
  };
  sim::SimWorld world_;
  rt::SpscRing<FrameRecord, 256> frames_;
  rt::SpscRing<Sent, 256> setpoints_;
  rt::SpscRing<SentPose, 256> poses_;
  std::atomic<double> throw_at_{-1.0};
  std::atomic<bool> throw_requested_{false};
  rt::LatestValue<SimTruth> truth_;
  std::atomic<bool> ended_{false};
};

// sim:// mocap: the world's frames, in order.
class SimMocapSource final : public io::MocapSource {
 public:
  explicit SimMocapSource(SimWorldTask& world) : world_(world) {}
  std::optional<flight::MocapFrame> receive(double timeout_s) override;
  io::MocapSourceStats stats() const override { return {frames_.load(), 0}; }

 private:
  SimWorldTask& world_;
  std::atomic<std::uint64_t> frames_{0};
};

// sim:// link: the world's radio (its latency and loss are the world's). It is always alive
// and reports no battery: the simulated vehicle has none.
class SimVehicleLink final : public io::VehicleLink {
 public:
  explicit SimVehicleLink(SimWorldTask& world) : world_(world) {}
  void send(double t, const firmware::LegacySetpoint& setpoint) override;
  void send_stop(double t) override;
  void send_pose(double t, const firmware::ExternalPose& pose) override;
  // The simulated world's vehicle has no thrust lock to keep released: nothing to do.
  void resume_airborne() override {}
  void service(double) override {}
  io::LinkStatus status(double t) const override;

 private:
  SimWorldTask& world_;
  std::uint64_t sent_ = 0, poses_ = 0;
};

}  // namespace hoop::daemon
