#include "core/flight/fault.hpp"

#include <array>

namespace hoop::flight {

namespace {

struct Words {
  std::string_view name, sentence;
};

constexpr std::array<Words, kFaultCount> kWords{{
    {"none", ""},
    {"mocap_stale", "the quad's mocap is stale"},
    {"geofence", "the quad left the geofence"},
    {"link_lost", "the link to the vehicle is lost"},
    {"battery_low", "the battery is below failsafes.battery.land"},
    {"plan_refused", "the planner refused the trial's first plan"},
    {"no_response",
     "the vehicle does not respond: it has not risen in 3 s of take-off thrust (locked by its "
     "firmware, a flat battery, or held down)"},
    {"takeoff_timeout", "the take-off did not settle at the hover point in takeoff_timeout"},
    {"fell",
     "it fell: it reached the floor ahead of the landing (the vehicle stopped its motors: a "
     "lost link, its own watchdog, or a crash)"},
    {"blind_descent_ended", "the blind descent ended without mocap: the motors are stopped"},
    {"control_exception", "an exception in the control loop (the daemon's log has its text)"},
    {"landing_timeout",
     "the landing did not land within landing_timeout of reaching the floor (standing on "
     "something, or held): the motors are stopped"},
}};

const Words& words(Fault fault) {
  const auto i = static_cast<std::size_t>(fault);
  return kWords[i < kWords.size() ? i : 0];
}

}  // namespace

std::string_view to_string(Fault fault) {
  return words(fault).name;
}

std::string_view describe(Fault fault) {
  return words(fault).sentence;
}

}  // namespace hoop::flight
