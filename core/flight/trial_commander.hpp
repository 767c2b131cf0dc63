#pragma once
// The trial's commander: the one owner of the trial state (core/trial/state_machine.hpp), of
// every arming check (arming_checks.hpp, run on an arm) and of every failsafe (link lost,
// battery low, stale mocap, geofence; and those its pipeline finds: no response, take-off
// timeout, landing timeout, refused plan, the blind descent's end, a control exception). Its inputs
// are typed facts and its faults one typed Fault; what entering a state takes (a reset loop, a
// landing's start) is its owner's, told through StateEntry on every change, in order. Like PX4's
// commander beside its controllers: the flight pipeline drives it, the virtual-time trials
// and the real-time daemon fly the same one. Allocation-free; once built, never throws.
// (Not the firmware's commander, core/firmware/commander.hpp: that one models how the
// Crazyflie takes setpoints.)

#include <Eigen/Core>
#include <array>
#include <optional>

#include "core/flight/arming_checks.hpp"
#include "core/flight/fault.hpp"
#include "core/flight/vehicle_health.hpp"
#include "core/trial/state_machine.hpp"
#include "core/util/result.hpp"

namespace hoop::flight {

// The config's values (PipelineSettings), none of their own: the constructor refuses a number
// left unset (NaN), naming it.
struct TrialCommanderSettings {
  trial::FailsafeAction failsafe = trial::FailsafeAction{};  // failsafes.action
  ArmingLimits arming;
  double battery_land = NAN;  // V: in flight, below this is the failsafe (failsafes.battery.land)
  Eigen::Vector3d geofence_min = Eigen::Vector3d::Constant(NAN);  // m (trial.geofence.min)
  Eigen::Vector3d geofence_max = Eigen::Vector3d::Constant(NAN);  // m (trial.geofence.max)
};

// What the failsafes watch at a tick, besides the vehicle's health.
struct FlightFacts {
  bool quad_fresh = false;  // the quad's position is younger than failsafes.mocap_stale
  Eigen::Vector3d quad_position = Eigen::Vector3d::Zero();  // its last sample
};

// Told of every state change, as it happens (a failsafe check can make two in one call).
class StateEntry {
 public:
  virtual void enter(trial::State from, trial::State to) = 0;

 protected:
  ~StateEntry() = default;
};

class TrialCommander {
 public:
  // m beyond the geofence before it is a fault: keeps a quad standing on the fence's floor
  // (often z = 0) inside it despite mocap noise.
  static constexpr double kFenceSlack = 0.02;

  TrialCommander(const TrialCommanderSettings& settings, StateEntry& entry);
  TrialCommander(const TrialCommander&) = delete;  // it holds its owner's StateEntry
  TrialCommander& operator=(const TrialCommander&) = delete;

  trial::State state() const { return state_; }

  // An operator's command. An arm that the state machine would take must pass every arming
  // check on `facts`; the one it failed is last_arm_refusal(), and the refusal's reason
  // (word_refusal) stays valid until the next command. Take-over is not a command.
  Result<trial::State, trial::Refusal> command(trial::Event event, const ArmingFacts& facts);
  std::optional<ArmCheck> last_arm_refusal() const { return last_arm_refusal_; }

  // The vehicle's link, battery and firmware as its link last reported them.
  void on_vehicle(const VehicleHealth& health) { vehicle_ = health; }
  const VehicleHealth& vehicle() const { return vehicle_; }

  // The trial's own progress (a settled hover, a throw, a commit, a crossing passed, ...).
  Result<trial::State, trial::Refusal> event(trial::Event event);
  // A fault: the configured failsafe, `why` kept as last_fault().
  Result<trial::State, trial::Refusal> raise(Fault why);
  // A fault whose one answer is the stop, whatever failsafes.action says: a landing that has
  // nowhere gentler to go (one that does not end, or leaves the geofence).
  Result<trial::State, trial::Refusal> stop(Fault why) {
    return raise(why, trial::FailsafeAction::kStop);
  }
  // A fault found after the fact, with nothing left to do (a vehicle that fell in a
  // landing): counted and kept, no transition.
  void record(Fault why);

  // In flight: the link's and the battery's faults first (a failsafe's way down already goes
  // on without either); then position older than the limit is lost (nothing is flown on it,
  // the guided landing included: the blind descent, or the stop); a quad outside the geofence
  // takes the failsafe, and one that leaves it while already descending is stopped, since that
  // is no landing. In the blind descent, fresh mocap hands the vehicle back to a guided
  // landing.
  void check_failsafes(const FlightFacts& facts);

  int faults() const { return faults_; }
  Fault last_fault() const { return last_fault_; }

 private:
  Result<trial::State, trial::Refusal> event(trial::Event e, trial::FailsafeAction failsafe);
  Result<trial::State, trial::Refusal> raise(Fault why, trial::FailsafeAction failsafe);

  TrialCommanderSettings settings_;
  StateEntry& entry_;
  trial::State state_ = trial::State::kDisarmed;
  VehicleHealth vehicle_;
  std::optional<ArmCheck> last_arm_refusal_;
  std::array<char, 128> refusal_words_{};  // the last arm refusal's reason, when worded
  int faults_ = 0;
  Fault last_fault_ = Fault::kNone;
};

}  // namespace hoop::flight
