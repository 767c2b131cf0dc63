#pragma once
// What the flight pipeline decided at one tick, for the flight log: the state it flew on (the
// observers' estimate, or the coasted one), the hoop as its observer saw it, the plan in
// flight and what it predicted, the reference, the command, and the health it acted on. The
// pipeline fills one per tick (FlightPipeline::last_tick()); the daemon logs it as columns
// (daemon/flight_log_columns.hpp), so that a flight can be explained tick by tick: why it
// replanned, what it expected of the hoop, what it asked of the vehicle and why it stopped.
// A plain, trivially copyable value (it crosses threads in a ring); nothing here allocates.

#include <array>
#include <cmath>
#include <cstdint>

#include "core/control/attitude_command.hpp"
#include "core/flight/fault.hpp"

namespace hoop::flight {

using Vec3 = std::array<double, 3>;
inline constexpr Vec3 kUnknown{NAN, NAN, NAN};

struct TickRecord {
  double t = 0.0;  // s, the tick's time
  // The quad as the loop flew on it: the estimate extrapolated to t, or, coasting through a
  // mocap gap, the reference plus the last measured error.
  Vec3 quad_position = kUnknown;  // m
  Vec3 quad_velocity = kUnknown;  // m/s
  Vec3 quad_euler = kUnknown;     // rad, roll pitch yaw
  bool coasting = false;
  // The hoop's motion fit, which the replans start from (NaN before one is valid).
  Vec3 hoop_position = kUnknown;  // m
  Vec3 hoop_velocity = kUnknown;  // m/s
  // The plan in flight: its number (plans flown since start-up, 0 none), the crossing it aims
  // at and the hoop's centre it predicts there.
  std::uint64_t plan = 0;
  double t_wp = NAN;                 // s
  Vec3 predicted_centre = kUnknown;  // m, at t_wp
  int replans = 0;                   // this trial's solved replans
  // What the loop tracked (NaN when not flying and in the blind descent, which flies no
  // position) and what went to the vehicle.
  Vec3 reference_position = kUnknown;  // m
  Vec3 reference_velocity = kUnknown;  // m/s
  control::AttitudeCommand command;    // through the thrust scale; all zero when not flying
  double thrust_scale = 1.0;
  // The health it acted on, and the last fault raised.
  bool link_alive = true;
  double battery_v = NAN;  // V; NaN unknown
  Fault last_fault = Fault::kNone;
  long outliers = 0;  // mocap samples not believed so far
};

}  // namespace hoop::flight
