#pragma once
// What a (re)started hoopd finds the vehicle doing (docs/failsafes.md "A restarted hoopd").
// The firmware levels a vehicle out 500 ms after its last setpoint and stops it at 2 s; a hoopd
// that died in flight is back inside that, and its first setpoint must not be the thrust-0 one
// that drops a flying vehicle. So nothing is sent until this says what is known: standing on the
// ground (the usual zero-thrust setpoints), flying (taken over and landed from where it is), or,
// after the hold, nothing (as on the ground: a vehicle in the air falls either way). A pure
// function of typed facts, so that its rule is tested beside it and the daemon only applies it.

namespace hoop::flight {

enum class Startup {
  kWaiting,   // not known yet: send nothing
  kOnGround,  // fresh mocap on the ground
  kInTheAir,  // fresh mocap above the ground with the link up: take it over
  kUnknown,   // the hold ran out with neither: proceed as on the ground
};

struct StartupFacts {
  double waited = 0.0;      // s since the decision was first asked for
  bool quad_fresh = false;  // the quad's position is younger than failsafes.mocap_stale
  bool quad_on_ground = false;
  bool link_alive = false;
};

// `hold`: s to wait for mocap and the link (failsafes.startup_hold).
constexpr Startup startup_verdict(const StartupFacts& f, double hold) {
  if (f.quad_fresh && f.quad_on_ground) return Startup::kOnGround;
  if (f.quad_fresh && f.link_alive) return Startup::kInTheAir;
  return f.waited >= hold ? Startup::kUnknown : Startup::kWaiting;
}

}  // namespace hoop::flight
