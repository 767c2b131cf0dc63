#pragma once
// When `hoopsim serve` throws the hoop: once per run, on the first of three triggers.
//   kParam   a client set the vehicle param hoopsim.throw to 1 (the daemon does, through
//            transports.trigger_param, when the operator's trigger is accepted): the release
//            is throw_delay later (the thrower's reaction, as sim.throw_delay in sim://);
//   kSignal  SIGUSR1 (`kill -USR1 PID`, a person's "throw now"): also throw_delay later;
//   kTimer   --throw-after S: the release is S seconds after the vehicle is first hovering
//            at the start, which is: within kHoverRadiusM of the start point, continuously,
//            for kHoverHoldS (the moment it has been so for kHoverHoldS).
// Later triggers are refused (and said so). Pure: the caller passes the time and the truth.

#include <Eigen/Core>
#include <optional>

namespace hoop::tools {

enum class ThrowTrigger { kParam, kSignal, kTimer };
const char* to_string(ThrowTrigger trigger);

struct ThrowDecision {
  bool accepted = false;
  double release_time = 0.0;  // when accepted: the world's release; else the earlier one
};

class ThrowControl {
 public:
  static constexpr double kHoverRadiusM = 0.1;
  static constexpr double kHoverHoldS = 1.0;

  // throw_after_s < 0: no timer.
  ThrowControl(const Eigen::Vector3d& start, double throw_delay_s, double throw_after_s);

  // A param or signal trigger at t.
  ThrowDecision request(ThrowTrigger trigger, double t);
  // The vehicle's true position at t: the timer's trigger when it is due (once), else nothing.
  // `hovering_since()` says when hovering was established.
  std::optional<ThrowDecision> observe(double t, const Eigen::Vector3d& position);

  bool thrown() const { return release_.has_value(); }
  std::optional<double> release_time() const { return release_; }
  std::optional<double> hovering_since() const { return hovering_at_; }

 private:
  Eigen::Vector3d start_;
  double delay_;
  double after_;
  std::optional<double> near_since_;
  std::optional<double> hovering_at_;
  std::optional<double> release_;
};

}  // namespace hoop::tools
