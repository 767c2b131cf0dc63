// The world's truth and its verdict (world_truth.hpp).

#include "tests/faults/world_truth.hpp"

#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>

namespace hoop::testing {

namespace {
constexpr double kAway = 0.5;      // m past the fence
constexpr double kFall = 2.0;      // m/s at touchdown
constexpr double kLanding = 0.6;   // m/s at touchdown
constexpr double kStopFall = 0.3;  // m: motors stopped higher than this is a fall
}  // namespace

std::vector<TruthRow> read_truth(const std::string& path) {
  std::vector<TruthRow> rows;
  std::ifstream in(path);
  std::string line;
  std::getline(in, line);  // header
  while (std::getline(in, line)) {
    TruthRow r;
    int ground = 0, locked = 0;
    if (std::sscanf(line.c_str(), "%lf,%lf,%lf,%lf,%lf,%lf,%lf,%d,%u,%d", &r.t, &r.x, &r.y, &r.z,
                    &r.vx, &r.vy, &r.vz, &ground, &r.thrust, &locked) != 10) {
      continue;  // a row being written
    }
    r.ground = ground != 0;
    r.locked = locked != 0;
    rows.push_back(r);
  }
  return rows;
}

Verdict judge(const std::vector<TruthRow>& rows, double from, const Fence& fence) {
  Verdict v;
  bool away = false, airborne = false, started_on_floor = true, any = false;
  const TruthRow* last = nullptr;
  const TruthRow* prev = nullptr;
  v.lowest_z = INFINITY;
  for (const TruthRow& r : rows) {
    if (r.t < from) {
      prev = &r;
      continue;
    }
    if (!any) started_on_floor = r.ground;
    any = true;
    v.max_z = std::max(v.max_z, r.z);
    const double p[3] = {r.x, r.y, r.z};
    for (int i = 0; i < 3; ++i) {
      if (p[i] < fence.min[i] - kAway || p[i] > fence.max[i] + kAway) away = true;
    }
    if (!r.ground) {
      airborne = true;
      v.lowest_z = std::min(v.lowest_z, r.z);
      // A stop is thrust 0 in the air that lasts to the floor; a plan may pass through
      // thrust 0 for a moment in a dive.
      if (r.thrust == 0 && prev && prev->thrust > 0 && !prev->ground) v.stop_height = r.z;
      if (r.thrust > 0) v.stop_height = -1;
    }
    if (r.ground && prev && !prev->ground && !v.touchdown_t) {
      v.touchdown_t = r.t;
      v.touchdown_v = std::sqrt(prev->vx * prev->vx + prev->vy * prev->vy + prev->vz * prev->vz);
    }
    prev = &r;
    last = &r;
  }
  if (!std::isfinite(v.lowest_z)) v.lowest_z = last ? last->z : 0.0;
  if (away) {
    v.outcome = "flew away";
  } else if (!last) {
    v.outcome = "no record";
  } else if (!last->ground) {
    v.outcome = "flying";
  } else if (!airborne && started_on_floor) {
    v.outcome = "on floor";
  } else if (v.touchdown_v > kFall || v.stop_height > kStopFall) {
    v.outcome = "fell";
  } else if (v.touchdown_v <= kLanding && last->thrust == 0) {
    v.outcome = "landed";
  } else {
    v.outcome = "descended";
  }
  return v;
}

std::string Verdict::to_string() const {
  char text[200];
  if (stop_height > 0.05) {
    std::snprintf(text, sizeof text,
                  "%s (touchdown %.2f m/s, max %.2f m, motors stopped at %.2f m)", outcome.c_str(),
                  touchdown_v, max_z, stop_height);
  } else {
    std::snprintf(text, sizeof text, "%s (touchdown %.2f m/s, max %.2f m)", outcome.c_str(),
                  touchdown_v, max_z);
  }
  return text;
}
}  // namespace hoop::testing
