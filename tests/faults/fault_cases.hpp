#pragma once
// Shared steps of the fault cases: reaching a flying state, and ending a case that the vehicle
// rode out with a normal landing (which proves it is still under control).

#include <gtest/gtest.h>

#include <string>

#include "tests/faults/fault_rig.hpp"

namespace hoop::testing {

// Flies from the ground to `state`: TakingOff (airborne), Hovering, a trial state
// (WaitingForThrow, Tracking, Committed, GoalHover) or Landing (1 s into a landing from hover).
// Hovering is reached 1 s of world time after the daemon says so: the state is entered when the
// climb arrives, while the thrust still swings through the take-off's overshoot (28000 to
// 48000 in the second before), and a fault that freezes the last setpoint (a link blackout)
// would freeze a sample of that swing rather than the hover's.
inline bool reach(FaultRig& rig, const std::string& state) {
  if (!rig.start()) return false;
  if (state == "TakingOff") return rig.take_off("TakingOff");
  if (!rig.take_off("Hovering")) return false;
  if (state == "Hovering") {
    rig.mark();
    rig.hold(1.0);
    return rig.daemon().state() == "Hovering";
  }
  if (state == "Landing") {
    if (rig.daemon().ctl("land").rc != 0) return false;
    if (!rig.daemon().wait_state("Landing")) return false;
    rig.mark();
    rig.hold(1.0);
    return rig.daemon().state() == "Landing";
  }
  if (state == "Committed") {
    // It lasts about 0.2 s, too short to catch by polling the state: its log line is enough
    // (the cut then falls in Committed or within a poll of its end, near the crossing).
    if (rig.daemon().ctl("trigger").rc != 0) return false;
    return rig.daemon().wait_log("-> Committed");
  }
  return rig.trial_to(state);
}

// The vehicle rode the fault out: it lands when asked (if it is not landing already) and is on
// the floor, motors stopped, within 30 s.
inline Verdict land_after(FaultRig& rig) {
  const std::string s = rig.daemon().state();
  if (s != "Landing" && s != "Disarmed") {
    wait_until([&] {
      const std::string now = rig.daemon().state();
      return now == "Hovering" || now == "Landing" || now == "Disarmed" ||
             rig.daemon().ctl("land").rc == 0;
    });
    if (rig.daemon().state() == "Hovering") (void)rig.daemon().ctl("land");
  }
  rig.wait_settled(30.0);
  return rig.verdict();
}

inline std::string records_text(const FaultRig::Records& r) {
  return std::to_string(r.files) + " log file(s), " + std::to_string(r.rows) + " rows" +
         (r.whole ? ", whole" : ", CUT") + ", " + std::to_string(r.trials) + " trial(s)";
}

}  // namespace hoop::testing
