#pragma once
// A flight played back from its flight log (`hoopsim replay`, docs/flight_log.md "Playing a
// flight back"): what the pipeline decided, tick by tick, gathered into what explains a
// flight: the states it passed through and for how long, each plan it flew and what that plan
// expected of the hoop against what the hoop's fit then saw, how far the quad was from its
// reference in each state, how hard it was commanded, and how the flight ended. A pure
// function of the log: the same file explains the same flight on any machine.

#include <Eigen/Core>
#include <string>
#include <vector>

#include "daemon/flight_log_reader.hpp"

namespace hoop::tools {

struct StateSpan {
  std::string state;
  // s, daemon time of its first row and of the next state's first (the last state's: its last
  // row)
  double from = 0.0, to = 0.0;
};

struct PlanFlown {
  long number = 0;       // plans flown since start-up
  double first_t = 0.0;  // s, the first row that flew it
  long replans = 0;      // the trial's solved replans at that row
  double t_wp = NAN;     // s, the crossing it aimed at
  Eigen::Vector3d predicted = Eigen::Vector3d::Constant(NAN);  // the hoop's centre at t_wp
  // The hoop's fitted centre at t_wp, from the row nearest it carried to t_wp on its fitted
  // velocity and gravity (NaN when the fit was unknown there, or t_wp is outside the log): what
  // the hoop was seen to do, against the plan's expectation. The fit is taken as of its row's
  // tick; it is a few milliseconds older (the mocap's latency), which this does not take out.
  Eigen::Vector3d seen = Eigen::Vector3d::Constant(NAN);
  double forecast_error() const { return (predicted - seen).norm(); }  // m, NaN if unknown
};

struct TrackingInState {
  std::string state;
  int rows = 0;                 // rows with both an estimate and a reference
  double rms = 0.0, max = 0.0;  // m, |estimate − reference|
};

struct FlightReplay {
  std::size_t rows = 0;
  double t_first = NAN, t_last = NAN;  // s
  std::vector<StateSpan> states;
  std::vector<PlanFlown> plans;
  std::vector<TrackingInState> tracking;  // in the order the states were first entered
  double max_tilt_deg = 0.0;              // the largest roll-pitch tilt commanded
  long max_thrust = 0;                    // the largest legacy thrust sent
  int rows_at_thrust_cap = 0;             // rows that sent 60000
  int coasting_rows = 0;                  // rows flown on the plan without a fresh quad sample
  std::string last_state, last_fault;
  bool link_alive_at_end = false;
  double battery_at_end = NAN;  // V
  long outliers = 0;            // mocap samples not believed, by the end
};

// Never throws for a log that FlightLog::parse accepted. `gravity` (m/s², vehicle.gravity)
// carries the hoop's fit to a plan's crossing time.
FlightReplay replay(const daemon::FlightLog& log, double gravity);
// The human-readable account `hoopsim replay` prints.
std::string describe(const FlightReplay& replay);

}  // namespace hoop::tools
