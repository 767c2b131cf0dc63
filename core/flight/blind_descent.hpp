#pragma once
// What the vehicle flies when its position is lost (trial::State::kBlindDescent): a fixed
// thrust profile that needs no position, modelled on the Crazyflie firmware's own answer to a
// silent ground station (docs/protocols/crazyflie.md "Supervisor and watchdogs": after 500 ms
// without setpoints it levels roll and pitch, zeroes the yaw rate and keeps the thrust; after
// 2 s it cuts the motors). hoopd does the same, but better informed:
//   - first it brakes what it knows it was doing, open loop from the velocity the last sample
//     and the commands sent since give (dead_reckoning.hpp):
//     a climb with thrust under hover, a horizontal dash with a tilt against it, each for the
//     time that takes at its deceleration (a loss in mid take-off or mid-crossing would
//     otherwise coast on for metres: issue 13's harness found a take-off that went to 8 m);
//   - then level attitude and no yaw rate, as the firmware does;
//   - thrust from the hover thrust the vehicle was really using (nominal hover plus the
//     altitude loop's integral, which holds the mass and battery error), not whatever the
//     last command was, so a loss in the middle of a dash does not keep the dash's thrust;
//   - first a push below hover to start down, then a hold under hover that keeps falling, a
//     little each second, to a floor: a hover estimate a few per cent high (a heavier or
//     weaker vehicle than the integral has seen, a sagging battery) still comes down, only
//     later, and a right one does not come down harder than a firm landing;
//   - the motors stop when a vehicle whose hover estimate is 4 % high would have reached the
//     floor, plus a margin, timed from the height the last sample was carried on to (the
//     firmware's 2 s cut knows no height). A vehicle already down sits out the rest at under
//     its weight.
// The numbers (BlindDescentProfile) and why they were chosen are in docs/failsafes.md.

#include <Eigen/Core>

#include "core/control/position_controller.hpp"

namespace hoop::flight {

struct BlindDescentProfile {
  // Braking: a climb under 60 % of hover (about 4 m/s² down), a dash with a 15° tilt (about
  // 2.6 m/s²); slower than 0.2 m/s is not braked.
  double brake_fraction = 0.60;
  double brake_tilt = 0.2618;  // rad
  double brake_from = 0.2;     // m/s
  // The dash braked is the velocity the vehicle will have once level: its velocity plus what
  // its tilt adds in the time its attitude loop takes to level (about 0.15 s; 0.16 s is the
  // lag integral of the loop's fit in dead_reckoning.hpp, for a step from rest). A
  // loss while the loop was already braking hard (GoalHover, 37° back at 1.2 m/s) had the
  // blind brake go on against a dash that was gone, and touched down at 1.6 m/s backwards.
  double level_time = 0.15;  // s
  // A descent under way faster than 0.6 m/s (a loss in or just after a descending pass; a
  // guided landing's 0.4 m/s is not braked) is braked at 125 % of hover, about 2.5 m/s² up,
  // to the push's own final speed, and goes on to the hold: by the profile's kinematics the
  // hold alone takes a 1 m/s descent from 1.8 m to the floor at about 1.8 m/s.
  double descent_brake_from = 0.6;  // m/s
  double descent_brake_fraction = 1.25;
  // Push: a = g·(1 − 0.9) ≈ 1 m/s² down for 0.5 s: about 0.5 m/s down, 0.12 m lower.
  double push_fraction = 0.90;  // of the hover thrust
  double push_time = 0.5;       // s
  // Hold: from 4 % under hover, 1.5 % less each second, never under 85 %.
  double hold_fraction = 0.96;
  double hold_ramp = 0.015;  // of the hover thrust, per second
  double hold_floor = 0.85;
  // The stop is timed for a hover estimate this much above the vehicle's real hover thrust,
  // the slowest descent the profile is sized for.
  double estimate_high = 0.04;
  double margin = 0.5;  // s after that touchdown
  // The hover thrust flown is the one the vehicle was using, kept within this share of the
  // nominal one (an integral wound up in a climb is not a hover estimate).
  double hover_band = 0.15;
};

// What the descent will fly, worked out once when it starts (it integrates up to a minute of
// the profile to time the stop).
struct BlindPlan {
  double hover = 0.0;          // N, the hover thrust the fractions apply to
  double climb_brake = 0.0;    // s under brake_fraction first (0: not climbing)
  double descent_brake = 0.0;  // s under descent_brake_fraction first (0: not descending)
  double push = 0.5;           // s of push_fraction next: less for a descent under way
  double roll = 0.0;           // rad, the horizontal brake's tilt...
  double pitch = 0.0;
  double tilt_time = 0.0;  // s ...held this long
  double stop_at = 0.0;    // s into the descent when the motors stop
};

struct BlindStart {
  double height = 0.0;  // m, the last sample's, carried on through the gap
  Eigen::Vector3d velocity = Eigen::Vector3d::Zero();  // m/s, world, its last estimate
  double yaw = 0.0;                                    // rad
  double roll = 0.0, pitch = 0.0;                      // rad, its last attitude
  double used_hover = 0.0;                             // N, nominal plus the altitude integral
  double nominal_hover = 0.0;                          // N, mass times g
  double g = NAN;              // m/s² (vehicle.gravity; the pipeline fills it)
  double drag_per_mass = 0.0;  // 1/s, vertical
  // 1/s, horizontal: a 3 m/s dash loses 0.7 m/s² to it, a quarter of the brake's own
  // deceleration, and a brake timed without it carried a quad cut at 3.7 m/s (the fault
  // suite's Committed_ForGood) back at 1.2 m/s.
  double horizontal_drag_per_mass = 0.0;
};

BlindPlan plan_blind_descent(const BlindDescentProfile& profile, const BlindStart& start);

struct BlindCommand {
  control::AttitudeCommand command;
  bool done = false;  // the profile ran out: stop the motors
};

// The fraction of the hover thrust commanded `since` seconds into the descent after a climb
// brake of `climb_brake` seconds (or a descent brake of `descent_brake` seconds), with a push
// of `push` seconds (< 0: the profile's).
double blind_fraction(const BlindDescentProfile& profile, double since, double climb_brake = 0.0,
                      double push = -1.0, double descent_brake = 0.0);

// The time from the start of the descent to the floor (z = 0) from `height` (m) rising at
// `v_up` (m/s), by the profile's kinematics with vertical drag `drag_per_mass` (1/s) and
// gravity `g`, for a vehicle whose real hover thrust is the estimate divided by
// (1 + `estimate_high`).
double blind_touchdown_time(const BlindDescentProfile& profile, double height, double g,
                            double drag_per_mass, double estimate_high = 0.0, double v_up = 0.0,
                            double climb_brake = 0.0, double push = -1.0,
                            double descent_brake = 0.0);

// The command `since` seconds into the descent.
BlindCommand blind_descent(const BlindDescentProfile& profile, const BlindPlan& plan, double since);

}  // namespace hoop::flight
