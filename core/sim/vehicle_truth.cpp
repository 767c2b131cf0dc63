#include "core/sim/vehicle_truth.hpp"

#include <algorithm>

#include "core/util/check.hpp"

namespace hoop::sim {

VehicleTruth draw_vehicle_truth(const Scenario::Vehicle& v, const model::QuadParams& nominal,
                                const RotorParams& nominal_rotors, Rng& rng) {
  const auto release = firmware::parse_release(v.firmware);
  HOOP_CHECK(release.has_value(), "vehicle.firmware '" << v.firmware << "' is not a release");
  auto factor = [&](const Distribution& d) { return std::max(kMinFactor, d.sample(rng)); };

  VehicleTruth t;
  t.body = nominal;
  t.rotors = nominal_rotors;
  t.body.mass = nominal.mass * factor(v.mass_factor);
  t.rotors.thrust_scale = nominal_rotors.thrust_scale * factor(v.thrust_scale);
  if (v.motor_lag_s) t.rotors.time_constant = std::max(0.0, v.motor_lag_s->sample(rng));
  t.body.inertia = nominal.inertia * factor(v.inertia_factor);
  for (int i = 0; i < 3; ++i) {
    t.marker_offset[i] = v.marker_offset[static_cast<std::size_t>(i)].sample(rng);
  }
  t.release = *release;
  t.battery_charge = std::clamp(v.battery_charge.sample(rng), 0.0, 1.0);
  return t;
}

}  // namespace hoop::sim
