#pragma once
// Why the pipeline took a failsafe: one typed fault per cause (docs/failsafes.md), raised by
// the checks in FlightPipeline and by its callers (the control task's exception containment).
// The sentence an operator reads is describe()'s, made at the edge (the transition log); the
// Monte Carlo's report and the tests compare the type.

#include <string_view>

namespace hoop::flight {

enum class Fault {
  kNone,
  kMocapStale,         // the quad's position older than failsafes.mocap_stale
  kGeofence,           // the quad outside the geofence
  kLinkLost,           // the vehicle's link down in flight
  kBatteryLow,         // the battery below failsafes.battery.land in flight
  kPlanRefused,        // the planner refused the trial's first plan
  kNoResponse,         // the take-off's thrust did not lift the vehicle
  kTakeoffTimeout,     // the take-off did not settle at the hover point
  kFell,               // the floor reached ahead of the landing
  kBlindDescentEnded,  // the blind descent ran out without mocap: motors stopped
  kControlException,   // a control tick threw (daemon/flight_tasks.hpp ControlTask)
  kLandingTimeout,     // the landing reached the floor and did not land: motors stopped
};
inline constexpr int kFaultCount = 12;

// "mocap_stale", "link_lost", ...: for logs, JSON and the Monte Carlo's tables.
std::string_view to_string(Fault fault);
// The operator's sentence: "the quad's mocap is stale", ...
std::string_view describe(Fault fault);

}  // namespace hoop::flight
