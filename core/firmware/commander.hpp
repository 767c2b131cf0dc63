#pragma once
// The Crazyflie's setpoint path and supervisor, as one model for the simulated vehicle
// (core/sim/crazyflie_plant) and the packet emulator behind `hoopsim serve`
// (io/emulation/crazyflie_emulator), which share one instance per vehicle. It follows
// bitcraze/crazyflie-firmware 2023.11 and later (crtp_commander_rpyt.c, crtp_commander_generic.c,
// commander.c, supervisor.c; docs/protocols/crazyflie.md "Supervisor and watchdogs"):
//   - legacy setpoints: thrust stays locked (0) until one setpoint with thrust 0 arrives;
//     thrust below 1000 is 0, above 60000 clamped;
//   - the supervisor runs at 25 Hz (every 40 ms): at its ticks it decides whether the vehicle
//     is flying (a motor above idle within the last 2 s), levels out a flying vehicle whose
//     setpoint is over 500 ms old (roll, pitch and yaw rate 0, thrust kept), and cuts and locks
//     one whose setpoint is over 2 s old until reboot. A vehicle that is not flying is never
//     locked: one that got thrust 0 and then sat silent on the ground flies again;
//   - tumble detection on the accelerometer's body z (in g): below 0.5 g for over 1 s, or
//     below -0.2 g for over 0.1 s, while flying: crashed, motors off until a recovery; free
//     fall (all three axes within 0.1 g) is a valid flight mode and resets the clock;
//   - the generic stop setpoint stops the motors until the next setpoint; notify-setpoint-stop
//     hands priority back after remain_valid (to a high-level commander, not modelled: motors
//     off from then on);
//   - the emergency stop latches until reboot; its watchdog, once started, fires when not
//     repeated within 1 s;
//   - arming (brushless platforms must be armed; brushed ones arm themselves).
// Time is the caller's, in seconds, non-decreasing. No allocation.

#include <cmath>
#include <cstdint>
#include <optional>

#include "core/firmware/legacy_setpoint.hpp"

namespace hoop::firmware {

enum class CommanderWatchdog : std::uint8_t {
  kIdle,      // no setpoint in effect (none yet, stopped, or priority handed back)
  kActive,    // the setpoint was under 500 ms old at the last supervisor tick
  kLevelled,  // 500 ms to 2 s: attitude levelled out, thrust kept
  kShutdown,  // over 2 s: motors cut (and locked, if the vehicle was flying)
};

class Commander {
 public:
  static constexpr double kSupervisorPeriod = 0.04;  // s: 25 Hz
  static constexpr double kLevelOutAfter = 0.5;      // s of setpoint age
  static constexpr double kShutdownAfter = 2.0;
  static constexpr double kFlyingHysteresis = 2.0;  // s since a motor last ran
  static constexpr double kEmergencyStopWatchdog = 1.0;
  static constexpr double kTiltAccZ = 0.5, kTiltTime = 1.0;  // g, s
  static constexpr double kUpsideDownAccZ = -0.2, kUpsideDownTime = 0.1;
  static constexpr double kFreeFallAcc = 0.1;

  // `lock_on_timeout`: the supervisor's lock (2023.06 and later); without it the 2 s timeout
  // only nulls the setpoint, in any state, as the commander of earlier releases did.
  explicit Commander(bool requires_arming = false, bool lock_on_timeout = true);
  // A reboot: everything back to power-on.
  void reset();

  // Time passes to t: the supervisor's ticks up to t (sticky outcomes: lock, crash, the
  // emergency stop's watchdog).
  void advance(double t);

  void legacy(const firmware::LegacySetpoint& setpoint, double t);
  void generic_stop(double t);
  void generic_other(double t);  // a generic setpoint of a type not modelled: only its age
  void notify_stop(double remain_valid_s, double t);
  void emergency_stop() { emergency_stopped_ = true; }
  void kick_emergency_stop_watchdog(double t);
  // The supervisor's arm request: true when granted (arming a locked vehicle is refused).
  bool request_arming(bool arm);
  // Crash recovery: true when the vehicle is not crashed, or was and is upright again.
  bool request_recovery();
  // The accelerometer (body frame, g), for tumble detection at the next ticks.
  void sense(double acc_x_g, double acc_y_g, double acc_z_g);

  // What the stabilizer flies at t (after advance(t)): the legacy setpoint after the lock,
  // cut, clamp and watchdog; thrust 0 when stopped, disarmed, locked, crashed or stopped by
  // an emergency.
  firmware::LegacySetpoint in_effect(double t) const;
  CommanderWatchdog watchdog(double t) const;
  bool flying(double t) const;  // the supervisor's "is flying" at its last tick before t

  std::optional<firmware::LegacySetpoint> last_legacy() const { return last_legacy_; }
  double last_setpoint_time() const { return last_setpoint_t_; }  // any setpoint; NaN: none
  bool thrust_locked() const { return thrust_locked_; }
  bool stopped() const { return stopped_; }
  bool emergency_stopped() const { return emergency_stopped_; }
  bool locked() const { return locked_; }  // the watchdog cut the motors in flight
  bool crashed() const { return crashed_; }
  bool armed() const { return armed_; }
  bool requires_arming() const { return requires_arming_; }

 private:
  static double tick_at_or_before(double t);
  bool down() const { return locked_ || emergency_stopped_ || crashed_; }
  bool motors_commanded(double t) const;  // thrust > 0 in effect, before the watchdog
  void supervise(double tick);

  bool requires_arming_;
  bool lock_on_timeout_;
  double now_ = -INFINITY;
  double last_tick_ = -INFINITY;

  std::optional<firmware::LegacySetpoint> last_legacy_;
  firmware::LegacySetpoint effective_{};  // last legacy setpoint after lock, cut and clamp
  double last_setpoint_t_ = NAN;
  double last_thrust_t_ = -INFINITY;  // a motor last ran (at a tick or a setpoint)
  bool thrust_locked_ = true;
  bool stopped_ = false;
  double released_at_ = INFINITY;  // notify-setpoint-stop: the setpoint is void from then on
  bool locked_ = false;
  bool crashed_ = false;
  bool emergency_stopped_ = false;
  bool estop_watchdog_started_ = false;
  double estop_watchdog_t_ = 0.0;
  bool armed_;

  // Tumble detection.
  double acc_[3] = {0.0, 0.0, 1.0};
  double tumble_since_ = NAN;
};

}  // namespace hoop::firmware
