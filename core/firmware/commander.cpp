// The Crazyflie's setpoint path and supervisor (core/firmware/commander.hpp).

#include "core/firmware/commander.hpp"

#include <algorithm>

namespace hoop::firmware {

Commander::Commander(bool requires_arming, bool lock_on_timeout)
    : requires_arming_(requires_arming),
      lock_on_timeout_(lock_on_timeout),
      armed_(!requires_arming) {}

void Commander::reset() {
  *this = Commander(requires_arming_, lock_on_timeout_);
}

double Commander::tick_at_or_before(double t) {
  // The ticks are k × 40 ms; the small slack keeps a tick that t names exactly.
  return std::floor(t / kSupervisorPeriod + 1e-9) * kSupervisorPeriod;
}

bool Commander::motors_commanded(double t) const {
  return last_legacy_.has_value() && !stopped_ && !down() && armed_ && effective_.thrust > 0 &&
         t < released_at_;
}

void Commander::advance(double t) {
  if (!(t > now_)) return;
  now_ = t;
  const double last = tick_at_or_before(t);
  // Ticks before the first call are not simulated: the vehicle was idle.
  double tick = std::isfinite(last_tick_) ? last_tick_ + kSupervisorPeriod : last;
  for (; tick <= last + 1e-12; tick += kSupervisorPeriod) supervise(tick);
  last_tick_ = last;
}

void Commander::supervise(double tick) {
  if (estop_watchdog_started_ && tick - estop_watchdog_t_ > kEmergencyStopWatchdog) {
    emergency_stopped_ = true;
  }
  const bool was_flying = tick - last_thrust_t_ < kFlyingHysteresis;
  if (lock_on_timeout_ && !locked_ && was_flying && std::isfinite(last_setpoint_t_) &&
      tick - last_setpoint_t_ > kShutdownAfter && tick < released_at_ && !stopped_) {
    locked_ = true;
  }
  // Tumble: tilted (body z below 0.5 g) for over 1 s, or upside down for over 0.1 s.
  const bool free_fall = std::fabs(acc_[0]) < kFreeFallAcc && std::fabs(acc_[1]) < kFreeFallAcc &&
                         std::fabs(acc_[2]) < kFreeFallAcc;
  if (free_fall || acc_[2] >= kTiltAccZ) {
    tumble_since_ = NAN;
  } else {
    if (std::isnan(tumble_since_)) tumble_since_ = tick;
    const double tumbled = tick - tumble_since_;
    if (was_flying &&
        (tumbled > kTiltTime || (acc_[2] < kUpsideDownAccZ && tumbled > kUpsideDownTime))) {
      crashed_ = true;
    }
  }
  if (motors_commanded(tick) && tick - last_setpoint_t_ <= kShutdownAfter) last_thrust_t_ = tick;
}

void Commander::legacy(const firmware::LegacySetpoint& s, double t) {
  advance(t);
  last_legacy_ = s;
  last_setpoint_t_ = t;
  stopped_ = false;
  released_at_ = INFINITY;
  if (s.thrust == 0) thrust_locked_ = false;
  effective_ = s;
  if (thrust_locked_ || s.thrust < firmware::kLegacyThrustMin) {
    effective_.thrust = 0;
  } else {
    effective_.thrust = std::min(s.thrust, firmware::kLegacyThrustMax);
  }
  if (motors_commanded(t)) last_thrust_t_ = t;
}

void Commander::generic_stop(double t) {
  advance(t);
  last_setpoint_t_ = t;
  stopped_ = true;
}

void Commander::generic_other(double t) {
  advance(t);
  last_setpoint_t_ = t;
}

void Commander::notify_stop(double remain_valid_s, double t) {
  advance(t);
  released_at_ = std::min(released_at_, t + remain_valid_s);
}

void Commander::kick_emergency_stop_watchdog(double t) {
  advance(t);
  estop_watchdog_started_ = true;
  estop_watchdog_t_ = t;
}

bool Commander::request_arming(bool arm) {
  if (arm && down()) return false;
  armed_ = arm;
  return true;
}

bool Commander::request_recovery() {
  if (locked_ || emergency_stopped_) return false;
  if (!crashed_) return true;
  const bool upright = acc_[2] >= kTiltAccZ;
  if (upright) crashed_ = false;
  return upright;
}

void Commander::sense(double ax, double ay, double az) {
  acc_[0] = ax;
  acc_[1] = ay;
  acc_[2] = az;
}

bool Commander::flying(double t) const {
  return tick_at_or_before(t) - last_thrust_t_ < kFlyingHysteresis ||
         (motors_commanded(t) && watchdog(t) != CommanderWatchdog::kShutdown);
}

CommanderWatchdog Commander::watchdog(double t) const {
  if (!std::isfinite(last_setpoint_t_) || stopped_ || t >= released_at_) {
    return CommanderWatchdog::kIdle;
  }
  // The supervisor sees the setpoint's age at its ticks; a setpoint newer than the last tick
  // is in effect at once.
  const double age = std::max(0.0, tick_at_or_before(t) - last_setpoint_t_);
  if (age > kShutdownAfter) return CommanderWatchdog::kShutdown;
  if (age > kLevelOutAfter) return CommanderWatchdog::kLevelled;
  return CommanderWatchdog::kActive;
}

firmware::LegacySetpoint Commander::in_effect(double t) const {
  if (!last_legacy_ || stopped_ || down() || !armed_ || t >= released_at_) return {};
  const CommanderWatchdog w = watchdog(t);
  if (w == CommanderWatchdog::kShutdown) return {};
  firmware::LegacySetpoint s = effective_;
  if (w == CommanderWatchdog::kLevelled) {
    s.roll_deg = 0;
    s.pitch_deg = 0;
    s.yaw_rate_deg_s = 0;
  }
  return s;
}

}  // namespace hoop::firmware
