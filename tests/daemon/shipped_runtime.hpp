#pragma once
// The daemon's runtime limits and a virtual trial's options as the config's schema gives them
// (daemon/from_config.hpp; the shipped logging gives a flight-log row every tick): the
// daemon layer's settings carry no defaults of their own either.

#include "daemon/from_config.hpp"

namespace hoop::testing {

inline daemon::RuntimeLimits shipped_limits() {
  return daemon::runtime_limits(config::Config{});
}

inline daemon::TrialOptions shipped_trial_options() {
  return daemon::trial_options(config::Config{});
}

}  // namespace hoop::testing
