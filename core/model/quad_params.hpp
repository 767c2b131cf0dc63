#pragma once
// Physical parameters of the planning model. Defaults are the Crazyflie 2.x with mocap markers
// (docs/protocols/crazyflie.md); the daemon fills this from the config's `vehicle` section.

#include <Eigen/Core>
#include <string>
#include <vector>

namespace hoop::model {

struct QuadParams {
  double mass = 0.032;  // kg; 27 g bare + markers, as the paper scales it
  // Principal moments of inertia Ixx, Iyy, Izz (kg m^2), Förster 2015.
  Eigen::Vector3d inertia{16.57e-6, 16.66e-6, 29.26e-6};
  // Translational drag A (N s/m, diagonal, world frame): the rotor-drag coefficients of
  // docs/protocols/crazyflie.md times the summed rotor speed at hover for 32 g (about 8200 rad/s).
  Eigen::Vector3d drag{7.5e-3, 7.5e-3, 8.5e-3};
  double gravity = 9.81;  // m/s^2
  // Collective thrust limit the planner may use (N). On the default power path (linear_0.120)
  // the legacy setpoint's 60000 cap gives 4 x 0.1099 = 0.4395 N: 0.43 leaves the tracking loop
  // 0.0095 N (3 % of the 0.314 N hover) and the plan a thrust-to-weight of 1.37, which a climb
  // of 0.8 m needs (docs/configuration.md, "Thrust and tilt limits").
  double thrust_max = 0.43;
  // The least collective thrust the planner plans and the position loop commands in a trial
  // (Tracking to GoalHover; take-off and landing keep the whole range) (N). The
  // paper's bound was 0, and its plans cut the thrust to dive: at a legacy command under the
  // firmware's 1000 cut the motors stop, and with them the attitude loop, which steers by
  // thrust differences. A descent's first plan did that, and the vehicle, uncontrolled, went
  // on to 66° of pitch against a commanded 40°. 0.15 N is about half the hover thrust.
  double thrust_min = 0.15;
  // Torque limits |τφ|, |τθ|, |τψ| (N m) for the planner's input box.
  Eigen::Vector3d torque_max{0.01, 0.01, 0.002};

  double hover_thrust() const { return mass * gravity; }

  bool operator==(const QuadParams&) const = default;
};

// A violated invariant: the field to blame (named as the struct and the config name it) and a
// message that carries the offending value.
struct ParamProblem {
  std::string field;
  std::string message;
};

// Every violated invariant; empty when valid.
std::vector<ParamProblem> validate(const QuadParams& params);

}  // namespace hoop::model
