#include "core/estimation/thrust_scale.hpp"

#include <algorithm>
#include <cmath>

#include "core/util/check.hpp"

namespace hoop::estimation {

ThrustScale::ThrustScale(double time_constant, double lowest, double highest)
    : tau_(time_constant), lowest_(lowest), highest_(highest) {
  HOOP_CHECK(std::isfinite(time_constant) && time_constant > 0.0,
             "time_constant = " << time_constant);
  HOOP_CHECK(lowest > 0.0 && lowest <= 1.0 && highest >= 1.0 && std::isfinite(highest),
             "bounds [" << lowest << ", " << highest << "]");
}

void ThrustScale::update(double dt, double sent_vertical, double hover) {
  if (!(dt > 0.0) || !std::isfinite(dt) || !std::isfinite(sent_vertical) || !(hover > 0.0)) {
    return;
  }
  const double alpha = 1.0 - std::exp(-dt / tau_);
  scale_ = std::clamp(scale_ + alpha * (sent_vertical / hover - scale_), lowest_, highest_);
}

}  // namespace hoop::estimation
