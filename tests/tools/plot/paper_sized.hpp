#pragma once
// A scenario with the paper's hoop and quad sizes, for the figures' tests: those sizes are a
// scenario file's required keys, which a bare sim::Scenario leaves unset (NaN).

#include "core/sim/scenario.hpp"

namespace hoop::plot::testing {

inline sim::Scenario paper_sized() {
  sim::Scenario sc;
  sc.quad.radius = 0.065;
  sc.hoop.radius = 0.44;
  sc.hoop.tube_radius = 0.01;
  return sc;
}

}  // namespace hoop::plot::testing
