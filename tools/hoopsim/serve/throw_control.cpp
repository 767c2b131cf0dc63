// hoopsim serve's throw triggers (throw_control.hpp).

#include "tools/hoopsim/serve/throw_control.hpp"

#include <cmath>

#include "core/util/check.hpp"

namespace hoop::tools {

const char* to_string(ThrowTrigger trigger) {
  switch (trigger) {
    case ThrowTrigger::kParam:
      return "param";
    case ThrowTrigger::kSignal:
      return "signal";
    case ThrowTrigger::kTimer:
      return "timer";
  }
  return "?";
}

ThrowControl::ThrowControl(const Eigen::Vector3d& start, double throw_delay_s, double throw_after_s)
    : start_(start), delay_(throw_delay_s), after_(throw_after_s) {
  HOOP_CHECK(std::isfinite(throw_delay_s) && throw_delay_s >= 0.0,
             "throw delay " << throw_delay_s << " s (sim.throw_delay or --throw-delay)");
}

ThrowDecision ThrowControl::request(ThrowTrigger trigger, double t) {
  if (release_) return {false, *release_};
  release_ = t + (trigger == ThrowTrigger::kTimer ? 0.0 : delay_);
  return {true, *release_};
}

std::optional<ThrowDecision> ThrowControl::observe(double t, const Eigen::Vector3d& position) {
  if (!hovering_at_) {
    if ((position - start_).norm() <= kHoverRadiusM) {
      if (!near_since_) near_since_ = t;
      if (t - *near_since_ >= kHoverHoldS) hovering_at_ = t;
    } else {
      near_since_.reset();
    }
  }
  if (after_ < 0.0 || !hovering_at_ || release_ || t < *hovering_at_ + after_) return std::nullopt;
  return request(ThrowTrigger::kTimer, t);
}

}  // namespace hoop::tools
