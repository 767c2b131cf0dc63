#pragma once
// The world's truth, for whoever needs to judge a run from outside the daemon (the fault
// harness in tests/faults/, a lab reviewing a failsafe): `hoopsim serve --truth FILE` writes the
// simulated vehicle's state every 10 ms as CSV, flushed row by row so that a reader sees it
// while the run goes on. Columns:
//   t        world time, s
//   x,y,z    the vehicle's position, m (z = 0 is the floor)
//   vx,vy,vz its velocity, m/s
//   ground   1 while it rests on the floor
//   thrust   the motors' legacy thrust in effect (after the firmware's lock, cut and watchdog)
//   locked   1 once the firmware's watchdog has locked the motors (until reboot)
// The daemon never sees this file: it flies on the NatNet frames and the CRTP replies alone.

#include <cstdio>
#include <memory>
#include <string>

#include "core/sim/crazyflie_plant.hpp"
#include "core/util/result.hpp"

namespace hoop::tools {

struct TruthSample {
  double t = 0.0;
  const sim::CrazyfliePlant* plant = nullptr;
  unsigned thrust = 0;
  bool locked = false;
};

class TruthLog {
 public:
  static constexpr double kPeriodS = 0.01;

  // A new file at `path` (truncated), with its header written.
  static Result<std::unique_ptr<TruthLog>> open(const std::string& path);
  ~TruthLog();
  TruthLog(const TruthLog&) = delete;
  TruthLog& operator=(const TruthLog&) = delete;

  // Writes a row when one is due (every kPeriodS of world time).
  void record(const TruthSample& s);

 private:
  explicit TruthLog(std::FILE* file) : file_(file) {}
  std::FILE* file_;
  double next_t_ = 0.0;
};

}  // namespace hoop::tools
