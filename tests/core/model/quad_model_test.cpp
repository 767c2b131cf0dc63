#include "core/model/quad_model.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "tests/shipped_settings.hpp"

namespace hoop::model {
namespace {

using Eigen::Vector3d;
using hoop::testing::shipped_vehicle;

// Entry-wise relative error against a reference, scaled per row: a row is one state
// derivative and shares its units, so its largest entry sets the scale for its small ones.
template <class M>
double row_scaled_error(const M& actual, const M& reference) {
  double worst = 0.0;
  for (Eigen::Index i = 0; i < reference.rows(); ++i) {
    const double scale = std::max(reference.row(i).cwiseAbs().maxCoeff(), 1e-12);
    worst = std::max(worst, (actual.row(i) - reference.row(i)).cwiseAbs().maxCoeff() / scale);
  }
  return worst;
}

struct Sample {
  State x;
  Input u;
};

Sample random_sample(std::mt19937& rng, const QuadParams& p) {
  std::uniform_real_distribution<double> pos(-5, 5), tilt(-M_PI / 3, M_PI / 3), yaw(-M_PI, M_PI),
      vel(-5, 5), rate(-5, 5), thrust(0, p.thrust_max), unit(-1, 1);
  Sample s;
  s.x << pos(rng), pos(rng), pos(rng), tilt(rng), tilt(rng), yaw(rng), vel(rng), vel(rng), vel(rng),
      rate(rng), rate(rng), rate(rng);
  s.u << thrust(rng), unit(rng) * p.torque_max[0], unit(rng) * p.torque_max[1],
      unit(rng) * p.torque_max[2];
  return s;
}

// Fourth-order central differences, steps scaled to each variable's range: accurate enough
// (truncation ~h⁴, rounding ~eps/h) to check Jacobians to 1e-6 even in the small entries.
template <class F>
Jacobians central_differences(F&& f, const State& x, const Input& u, const QuadParams& p) {
  auto derivative = [&](auto&& at, double h) {
    // Differences first, so that an entry that does not depend on the variable comes out 0.
    return State(((at(-2 * h) - at(2 * h)) + 8 * (at(h) - at(-h))) / (12 * h));
  };
  Jacobians fd;
  for (int i = 0; i < kStateDim; ++i) {
    fd.a.col(i) = derivative(
        [&](double d) {
          State shifted = x;
          shifted[i] += d;
          return State(f(shifted, u));
        },
        1e-4 * std::max(1.0, std::abs(x[i])));
  }
  const double input_scale[kInputDim] = {p.thrust_max, p.torque_max[0], p.torque_max[1],
                                         p.torque_max[2]};
  for (int i = 0; i < kInputDim; ++i) {
    fd.b.col(i) = derivative(
        [&](double d) {
          Input shifted = u;
          shifted[i] += d;
          return State(f(x, shifted));
        },
        1e-3 * input_scale[i]);
  }
  return fd;
}

class QuadModelTest : public ::testing::Test {
 protected:
  QuadParams params = shipped_vehicle();
  QuadModel model{params};
};

struct WorstErrors {
  double a = 0;
  double b = 0;
};

// Over 1000 random states and inputs: the largest row-scaled error of the analytic Jacobians
// that `with_jacobians(x, u, jac)` returns against differences of `plain(x, u)`, which must
// also agree with its value. Discrete steps are checked at the origin: position does not
// enter the dynamics, and there it adds no rounding to the small position rows (≈ dt² / m).
template <class WithJacobians, class Plain>
WorstErrors worst_jacobian_errors(unsigned seed, const QuadParams& params,
                                  WithJacobians&& with_jacobians, Plain&& plain, bool at_origin) {
  std::mt19937 rng(seed);
  WorstErrors worst;
  for (int trial = 0; trial < 1000; ++trial) {
    Sample s = random_sample(rng, params);
    if (at_origin) s.x.segment<3>(kPos).setZero();
    Jacobians analytic;
    const State value = with_jacobians(s.x, s.u, analytic);
    EXPECT_LT((value - plain(s.x, s.u)).norm(), 1e-12 * (1 + value.norm()));
    const Jacobians fd = central_differences(plain, s.x, s.u, params);
    worst.a = std::max(worst.a, row_scaled_error(analytic.a, fd.a));
    worst.b = std::max(worst.b, row_scaled_error(analytic.b, fd.b));
  }
  return worst;
}

TEST_F(QuadModelTest, ContinuousJacobiansMatchCentralDifferences) {
  const WorstErrors worst = worst_jacobian_errors(
      2026, params,
      [&](const State& x, const Input& u, Jacobians& j) { return model.derivative(x, u, j); },
      [&](const State& x, const Input& u) { return model.derivative(x, u); }, false);
  EXPECT_LE(worst.a, 1e-6);
  EXPECT_LE(worst.b, 1e-6);
}

TEST_F(QuadModelTest, DiscreteJacobiansMatchCentralDifferencesOfTheStep) {
  const double dt = 0.01;
  const WorstErrors worst = worst_jacobian_errors(
      99, params,
      [&](const State& x, const Input& u, Jacobians& j) { return model.step(x, u, dt, j); },
      [&](const State& x, const Input& u) { return model.step(x, u, dt); }, true);
  EXPECT_LE(worst.a, 1e-6);
  EXPECT_LE(worst.b, 1e-6);
}

TEST_F(QuadModelTest, ConstantAccelerationJacobiansMatchCentralDifferencesOfTheStep) {
  const double dt = 0.01;
  const WorstErrors worst = worst_jacobian_errors(
      5, params,
      [&](const State& x, const Input& u, Jacobians& j) {
        return model.step_constant_acceleration(x, u, dt, j);
      },
      [&](const State& x, const Input& u) { return model.step_constant_acceleration(x, u, dt); },
      true);
  EXPECT_LE(worst.a, 1e-6);
  EXPECT_LE(worst.b, 1e-6);
}

// Both discretizations agree with each other to the order the cheap one promises.
TEST_F(QuadModelTest, ConstantAccelerationStepTracksRk4ToSecondOrder) {
  std::mt19937 rng(8);
  for (int trial = 0; trial < 100; ++trial) {
    const Sample s = random_sample(rng, params);
    // Small steps: at 10 ms these random states (full torque, 5 rad/s) are not yet asymptotic.
    const double e1 =
        (model.step_constant_acceleration(s.x, s.u, 0.0025) - model.step(s.x, s.u, 0.0025)).norm();
    const double e2 =
        (model.step_constant_acceleration(s.x, s.u, 0.00125) - model.step(s.x, s.u, 0.00125))
            .norm();
    // Local error O(dt²): halving dt divides it by about 4 (first order would give 2).
    EXPECT_LT(e2, 0.35 * e1 + 1e-14);
  }
}

TEST_F(QuadModelTest, HoverThrustHoldsAHoverStateStill) {
  const State hover = QuadModel::hover_state({0.5, -1.0, 2.0}, 0.7);
  EXPECT_LT(model.derivative(hover, model.hover_input()).norm(), 1e-15);
  State x = hover;
  for (int i = 0; i < 1000; ++i) x = model.step(x, model.hover_input(), 0.01);
  EXPECT_LT((x - hover).norm(), 1e-12);
}

TEST_F(QuadModelTest, FreeFallWithZeroThrustIsMinusG) {
  const State rest = QuadModel::hover_state({0, 0, 10});
  const State xd = model.derivative(rest, Input::Zero());
  EXPECT_DOUBLE_EQ(xd[kVel + 2], -params.gravity);
  EXPECT_DOUBLE_EQ(xd.segment<2>(kVel).norm(), 0.0);

  // Without drag the fall is exactly the parabola; RK4 integrates it without error.
  QuadParams no_drag = params;
  no_drag.drag.setZero();
  const QuadModel vacuum(no_drag);
  State x = rest;
  for (int i = 0; i < 100; ++i) x = vacuum.step(x, Input::Zero(), 0.01);
  EXPECT_NEAR(x[kPos + 2], 10.0 - 0.5 * params.gravity, 1e-12);
  EXPECT_NEAR(x[kVel + 2], -params.gravity, 1e-12);
}

TEST_F(QuadModelTest, PureYawTorqueSpinsAboutZWithoutTranslation) {
  const State start = QuadModel::hover_state({1, 2, 3});
  Input u = model.hover_input();
  u[3] = 0.5 * params.torque_max[2];
  const double yaw_accel = u[3] / params.inertia[2];
  EXPECT_NEAR(model.derivative(start, u)[kEulerRate + 2], yaw_accel, 1e-9 * yaw_accel);
  State x = start;
  const double t = 0.5;
  for (int i = 0; i < 50; ++i) x = model.step(x, u, 0.01);
  EXPECT_NEAR(x[kEuler + 2], 0.5 * yaw_accel * t * t, 1e-9);
  EXPECT_NEAR(x[kEulerRate + 2], yaw_accel * t, 1e-9);
  EXPECT_LT((x.segment<3>(kPos) - start.segment<3>(kPos)).norm(), 1e-12);
  EXPECT_LT(x.segment<2>(kEuler).norm(), 1e-12);
  EXPECT_LT(x.segment<3>(kVel).norm(), 1e-12);
}

TEST_F(QuadModelTest, DragDeceleratesAGlideAtTheRateAOverMPredicts) {
  State x = QuadModel::hover_state({0, 0, 2});
  x[kVel + 0] = 3.0;
  x[kVel + 1] = -2.0;
  const double t = 1.0;
  for (int i = 0; i < 100; ++i) x = model.step(x, model.hover_input(), 0.01);
  EXPECT_NEAR(x[kVel + 0], 3.0 * std::exp(-params.drag[0] / params.mass * t), 1e-9);
  EXPECT_NEAR(x[kVel + 1], -2.0 * std::exp(-params.drag[1] / params.mass * t), 1e-9);
  EXPECT_NEAR(
      x[kPos + 0],
      3.0 * params.mass / params.drag[0] * (1 - std::exp(-params.drag[0] / params.mass * t)), 1e-9);
  EXPECT_NEAR(x[kVel + 2], 0.0, 1e-12);
}

TEST_F(QuadModelTest, RollTorqueAtLevelTiltsAboutXOnly) {
  Input u = model.hover_input();
  u[1] = 1e-3;
  const State xd = model.derivative(QuadModel::hover_state({0, 0, 1}), u);
  EXPECT_NEAR(xd[kEulerRate + 0], 1e-3 / params.inertia[0], 1e-6);
  EXPECT_NEAR(xd[kEulerRate + 1], 0.0, 1e-12);
  EXPECT_NEAR(xd[kEulerRate + 2], 0.0, 1e-12);
}

TEST(QuadModelParams, InvalidParametersThrowNamingTheValue) {
  QuadParams p = shipped_vehicle();
  p.mass = -0.1;
  try {
    QuadModel bad(p);
    FAIL() << "a negative mass was accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("mass must be a positive finite number, is -0.1"),
              std::string::npos)
        << e.what();
  }
  QuadParams weak = shipped_vehicle();
  weak.thrust_max = 0.2;  // below m g = 0.314 N
  EXPECT_THROW(QuadModel{weak}, std::invalid_argument);
  QuadParams odd = shipped_vehicle();
  odd.inertia = {1e-6, 1e-6, 5e-6};
  EXPECT_FALSE(validate(odd).empty());
}

// The vehicle's figures are the config's (vehicle.*): left unset, the model is not built, and the
// refusal names each field with its value.
TEST(QuadModelParams, AnUnsetVehicleIsRefusedNamingEachField) {
  EXPECT_TRUE(validate(shipped_vehicle()).empty());
  try {
    QuadModel unset{QuadParams{}};
    FAIL() << "an unset vehicle was accepted";
  } catch (const std::invalid_argument& e) {
    const std::string what = e.what();
    for (const char* expected :
         {"mass must be a positive finite number, is nan", "gravity", "thrust_max", "inertia.x",
          "torque_max.z", "drag.y must be a non-negative finite number, is nan"}) {
      EXPECT_NE(what.find(expected), std::string::npos) << expected << " in " << what;
    }
  }
  QuadParams no_floor = shipped_vehicle();
  no_floor.thrust_min = NAN;
  const std::vector<ParamProblem> problems = validate(no_floor);
  ASSERT_EQ(problems.size(), 1u);
  EXPECT_EQ(problems[0].field, "thrust_min");
}

}  // namespace
}  // namespace hoop::model
