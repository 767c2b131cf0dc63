#pragma once
// Physical parameters of the planning model. The config's `vehicle` section fills them: its
// schema (config/schema.hpp) declares the nominal vehicle's figures (the Crazyflie 2.x with
// mocap markers) and why they are what they are. Here they are NaN until it does, and
// validate() (and with it QuadModel and flight::check_settings) refuses them so, naming the
// field; the simulated plant refuses the mass, gravity and inertia it flies on.

#include <Eigen/Core>
#include <cmath>
#include <string>
#include <vector>

namespace hoop::model {

struct QuadParams {
  double mass = NAN;  // kg, with the mocap markers (vehicle.mass)
  // Principal moments of inertia Ixx, Iyy, Izz (kg m^2; vehicle.inertia).
  Eigen::Vector3d inertia = Eigen::Vector3d::Constant(NAN);
  // Translational drag A (N s/m, diagonal, world frame; vehicle.drag).
  Eigen::Vector3d drag = Eigen::Vector3d::Constant(NAN);
  double gravity = NAN;  // m/s^2 (vehicle.gravity)
  // Collective thrust limit the planner may use (N; vehicle.thrust_max).
  double thrust_max = NAN;
  // The least collective thrust the planner plans and the position loop commands in a trial
  // (Tracking to GoalHover; take-off and landing keep the whole range) (N; vehicle.thrust_min).
  double thrust_min = NAN;
  // Torque limits |τφ|, |τθ|, |τψ| (N m) for the planner's input box (vehicle.torque_max).
  Eigen::Vector3d torque_max = Eigen::Vector3d::Constant(NAN);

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
