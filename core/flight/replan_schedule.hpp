#pragma once
// When a trial replans, commits and has passed the hoop (docs/design.md "The controller"):
// replans on a fixed grid of planner.replan_period from the throw, with at most one request
// unanswered (a slot that finds the planner busy is skipped); the plan is committed to after
// commit_after_replans replans, or once the crossing is nearer than commit_window, measured
// from when the last replan was asked for; the crossing is behind the quad kPassedAfter after
// it. Pure timing: the pipeline makes the requests and flies the answers. Allocation-free;
// never throws.

namespace hoop::flight {

class ReplanSchedule {
 public:
  static constexpr double kPassedAfter = 0.15;  // s after t_wp the crossing is behind us

  ReplanSchedule(double replan_period, double control_period, int commit_after_replans,
                 double commit_window)
      : replan_period_(replan_period),
        control_period_(control_period),
        commit_after_(commit_after_replans),
        commit_window_(commit_window) {}

  // A trial's tracking begins at t: its first slot is the next tick's check.
  void start(double t) {
    since_ = t;
    next_ = kNow;
  }
  // Whether the tick at t has a replan slot; then the next slot is one period on. Half a tick
  // of tolerance: t + period lands a hair past the tick it means, and must not slip to the
  // next one.
  bool due(double t) {
    if (t + 0.5 * control_period_ < next_) return false;
    next_ = (next_ == kNow ? t : next_) + replan_period_;
    return true;
  }
  bool awaiting() const { return awaiting_; }
  void asked() { awaiting_ = true; }
  void answered() { awaiting_ = false; }
  // An answer to a request made at `requested_at` is this trial's.
  bool current(double requested_at) const { return requested_at >= since_; }
  bool commit_due(int replans, double t_wp, double t) const {
    return replans >= commit_after_ || (replans > 0 && t_wp - t < commit_window_);
  }
  static bool passed(double t_wp, double t) { return t > t_wp + kPassedAfter; }

 private:
  static constexpr double kNow = -1e9;  // no slot yet: the first check is one
  double replan_period_, control_period_;
  int commit_after_;
  double commit_window_;
  double since_ = 0.0;
  double next_ = kNow;
  bool awaiting_ = false;
};

}  // namespace hoop::flight
