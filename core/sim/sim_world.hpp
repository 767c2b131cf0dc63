#pragma once
// The simulated world of one trial, stepped in virtual time (1 ms physics): the simulated
// Crazyflie and the thrown hoop, cameras at the scenario's rate with latency, noise and
// dropouts, a radio with its latency and loss, and the crossing scorer. Everything random is
// drawn from the trial's generator in a fixed order, so a trial is reproducible from
// (scenario, seed, index). The flight software is not here: daemon/virtual_trial.cpp runs it
// against this world through mocap frames in and setpoints out.

#include <cmath>
#include <deque>
#include <optional>

#include "core/firmware/external_pose.hpp"
#include "core/firmware/legacy_setpoint.hpp"
#include "core/flight/mocap_frame.hpp"
#include "core/scoring/crossing_scorer.hpp"
#include "core/sim/crazyflie_plant.hpp"
#include "core/sim/hoop.hpp"
#include "core/sim/scenario.hpp"
#include "core/sim/trial_result.hpp"

namespace hoop::sim {

class SimWorld {
 public:
  // Draws the trial (throw, latencies, noise, then the true vehicle around the nominal
  // `vehicle` and `rotors`) from `rng`, which the world keeps using, and flies the drawn
  // vehicle. The scenario must outlive the world.
  SimWorld(const Scenario& scenario, const model::QuadParams& vehicle, const RotorParams& rotors,
           Rng rng);

  // The world's one step to t (1 ms of physics), for every driver alike: the virtual-time
  // trials (daemon/virtual_trial.cpp), the real-time sim:// world (daemon/sim_world_task.hpp)
  // and hoopsim serve (tools/hoopsim/serve). In order: physics up to t (the setpoints that
  // arrived, the plant, the scorer, the camera frames captured by t); each frame that has
  // arrived by t to `on_frame`; then `turn()`, the room's turn at t (the flight software, the
  // packet emulator, the thrower: what it sends and whether it throws, via send(),
  // send_pose() and throw_hoop_at()); then the world's end of the step (a due release).
  template <class OnFrame, class Turn>
  void advance(double t, OnFrame&& on_frame, Turn&& turn) {
    step(t);
    while (const auto frame = arrived_frame(t)) on_frame(*frame);
    turn();
    finish_step(t);
  }
  // A setpoint sent at t: lost with the radio's probability, else received after its latency.
  void send(double t, const firmware::LegacySetpoint& setpoint);
  // An external pose streamed at t: over the same radio (latency and loss) to the vehicle's
  // onboard estimator.
  void send_pose(double t, const firmware::ExternalPose& pose);
  // The world's radio for packets a carrier brings (hoopsim serve): whether one sent now is
  // lost (drawn with the scenario's probability) and how long the others take.
  bool radio_loses() { return chance_(rng_) < sc_.radio.loss_probability; }
  double radio_latency() const { return draw_.radio_latency; }
  // The vehicle's firmware, for the packet emulator that speaks for it.
  firmware::CrazyflieFirmware& vehicle_firmware() { return plant_.firmware(); }
  // The hoop leaves the hand at t (once).
  void throw_hoop_at(double t);

  const TrialDraw& draw() const { return draw_; }
  const CrazyfliePlant& plant() const { return plant_; }
  const std::optional<FlyingHoop>& hoop() const { return hoop_; }
  const CrossingScorer& scorer() const { return scorer_; }
  double release_time() const { return release_; }
  bool thrown() const { return release_ > 0.0; }
  double hoop_down() const { return hoop_down_; }

 private:
  void step(double t);
  std::optional<flight::MocapFrame> arrived_frame(double t);
  void finish_step(double t);  // releases the hoop when due

  struct Delivery {
    double at;
    flight::MocapFrame frame;
  };
  struct Radioed {
    double at;
    firmware::LegacySetpoint setpoint;
  };
  struct RadioedPose {
    double at;
    firmware::ExternalPose pose;
  };

  const Scenario& sc_;
  Rng rng_;
  TrialDraw draw_;
  CrazyfliePlant plant_;
  CrossingScorer scorer_;
  FlyingHoop held_;  // in the hand until thrown
  std::optional<FlyingHoop> hoop_;
  double gravity_;
  double release_ = -1.0;
  double hoop_down_ = 1e9;
  long next_frame_ = 0;
  double stepped_to_ = -INFINITY;  // the last step's t: a world never steps back in time
  std::deque<Delivery> mocap_;
  std::deque<Radioed> radio_;
  std::deque<RadioedPose> poses_;
  std::uniform_real_distribution<double> chance_{0.0, 1.0};
};

}  // namespace hoop::sim
