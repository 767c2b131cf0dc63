#include "core/slq/lqr.hpp"

#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>

#include "tests/core/slq/slq_fixtures.hpp"

namespace hoop::slq {
namespace {

using hoop::testing::shipped_vehicle;

TEST(Dare, SolvesTheRiccatiEquationAndStabilizesHover) {
  const model::QuadModel quad{shipped_vehicle()};
  model::Jacobians jac;
  quad.step_constant_acceleration(model::QuadModel::hover_state({0, 0, 1}), quad.hover_input(),
                                  0.01, jac);
  const SlqWeights w = testing::sim_settings().weights;
  const auto lqr = solve_dare(jac.a, jac.b, w.q, w.r);
  ASSERT_TRUE(lqr.has_value());
  EXPECT_LT(lqr->doublings, 40);

  const model::StateMatrix& p = lqr->cost_to_go;
  const model::StateMatrix& a = jac.a;
  const model::InputMatrix& b = jac.b;
  const Eigen::Matrix4d s = Eigen::Matrix4d(w.r.asDiagonal()) + b.transpose() * p * b;
  const model::StateMatrix residual = model::StateMatrix(w.q.asDiagonal()) + a.transpose() * p * a -
                                      a.transpose() * p * b * s.inverse() * b.transpose() * p * a -
                                      p;
  EXPECT_LT(residual.norm(), 1e-9 * p.norm());

  const model::StateMatrix closed = a - b * lqr->gain;
  const double radius =
      Eigen::EigenSolver<model::StateMatrix>(closed).eigenvalues().cwiseAbs().maxCoeff();
  EXPECT_LT(radius, 1.0);
}

TEST(Dare, RefusesAnInputWeightThatIsNotPositive) {
  const model::StateMatrix a = model::StateMatrix::Identity();
  const model::InputMatrix b = model::InputMatrix::Zero();
  model::Input r = model::Input::Ones();
  r[2] = 0.0;
  EXPECT_FALSE(solve_dare(a, b, model::State::Ones(), r).has_value());
}

}  // namespace
}  // namespace hoop::slq
