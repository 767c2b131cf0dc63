#pragma once
// What really happened to the vehicle, read from `hoopsim serve --truth` (its CSV:
// tools/hoopsim/serve/truth_log.hpp), and the words the fault table uses for it:
//   flew away   it went more than 0.5 m past the geofence;
//   fell        it hit the floor faster than 2 m/s (a free fall from 0.2 m), or with the motors
//               stopped from higher than 0.3 m;
//   landed      it came down at 0.6 m/s or slower with its motors stopped after;
//   descended   it came down faster than a landing but slower than a fall (the blind descent);
//   flying      it is still in the air at the end of the record;
//   on floor    it never left the floor.
// A Crazyflie survives a 2 m/s touchdown (about the impact of its own 0.2 m drop); "fell" is
// the outcome a failsafe should leave only when nothing safer was possible (a stop).

#include <optional>
#include <string>
#include <vector>

namespace hoop::testing {

struct TruthRow {
  double t = 0, x = 0, y = 0, z = 0, vx = 0, vy = 0, vz = 0;
  bool ground = false;
  unsigned thrust = 0;
  bool locked = false;
};

std::vector<TruthRow> read_truth(const std::string& path);

struct Fence {
  double min[3] = {-3, -3, 0}, max[3] = {3, 3, 3.5};
};

struct Verdict {
  std::string outcome;       // the words above
  double max_z = 0.0;        // m, highest point after `from`
  double touchdown_v = 0.0;  // m/s, speed at the first touchdown after `from` (0: none)
  double stop_height = -1;   // m, height where the motors went to 0 for good in the air (-1: never)
  double lowest_z = 0.0;     // m, lowest point after `from` while airborne
  std::optional<double> touchdown_t;
  std::string to_string() const;
};

// The verdict on the rows from world time `from` on (the fault's start).
Verdict judge(const std::vector<TruthRow>& rows, double from, const Fence& fence = {});

}  // namespace hoop::testing
