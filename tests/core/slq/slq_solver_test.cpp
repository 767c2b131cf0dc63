#include "core/slq/slq_solver.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "tests/core/slq/slq_fixtures.hpp"

namespace hoop::slq {
namespace {

using hoop::testing::shipped_vehicle;
using model::Input;
using model::kEuler;
using model::kPos;
using model::kVel;
using model::State;
using testing::FallingHoop;
using testing::Fig2;

Eigen::Vector3d position(const State& x) {
  return x.segment<3>(kPos);
}

// The plan's position at absolute time t, interpolated between knots.
Eigen::Vector3d position_at(const Plan& plan, double t) {
  const double s = (t - plan.t0) / plan.dt;
  const int k = static_cast<int>(std::floor(s));
  const double f = s - k;
  return (1 - f) * position(plan.states[static_cast<std::size_t>(k)]) +
         f * position(plan.states[static_cast<std::size_t>(k + 1)]);
}

TEST(SlqSolver, Fig2OneIterationPassesTheWaypointTheSeedMisses) {
  const Fig2 fig;
  const Eigen::Vector3d waypoint = position(fig.waypoint.at(1.0));
  SlqSolver solver(shipped_vehicle(), Fig2::settings(1));

  const auto seed = solver.begin(fig.problem(), Start::kCold);
  ASSERT_TRUE(seed);
  const double seed_miss = (position(solver.nominal_states()[100]) - waypoint).norm();
  EXPECT_GT(seed_miss, 0.5) << "the LQR seed flies straight to the goal";

  const auto report = solver.solve(fig.problem(), Start::kCold);
  ASSERT_TRUE(report) << report.error().describe();
  EXPECT_EQ(report->iterations, 1);
  const Plan& plan = solver.plan();
  EXPECT_LT((position_at(plan, 1.0) - waypoint).norm(), 0.05);
  EXPECT_LT((position(plan.states.back()) - position(fig.problem().goal)).norm(), 0.05);
  EXPECT_LT(report->final_cost, 0.1 * report->cost[0]);
}

TEST(SlqSolver, Fig2MoreIterationsLowerTheCostMonotonically) {
  const Fig2 fig;
  SlqSettings settings = Fig2::settings(8);
  settings.tolerance = 0.0;
  SlqSolver solver(shipped_vehicle(), settings);
  const auto report = solver.solve(fig.problem(), Start::kCold);
  ASSERT_TRUE(report);
  ASSERT_EQ(report->iterations, 8);
  for (int i = 1; i <= report->iterations; ++i) {
    EXPECT_LE(report->cost[static_cast<std::size_t>(i)],
              report->cost[static_cast<std::size_t>(i - 1)])
        << "iteration " << i;
  }
  EXPECT_LT(report->cost[8], report->cost[1]);
}

TEST(SlqSolver, Rk4DiscretizationSolvesFig2Too) {
  const Fig2 fig;
  SlqSettings settings = Fig2::settings(1);
  settings.integrator = Integrator::kRk4;
  SlqSolver solver(shipped_vehicle(), settings);
  ASSERT_TRUE(solver.solve(fig.problem(), Start::kCold));
  EXPECT_LT((position_at(solver.plan(), 1.0) - position(fig.waypoint.at(1.0))).norm(), 0.05);
}

TEST(SlqSolver, MeetsAFallingHoopInPositionAndAlongItsNormal) {
  const FallingHoop hoop;
  // The shipped velocity weight is light (5: the quad may follow some of the hoop's fall);
  // weighted like a hard target, the velocity must come out along the normal.
  SlqSettings settings = testing::sim_settings(1);
  settings.weights.w_p.segment<3>(kVel).setConstant(50.0);
  SlqSolver solver(shipped_vehicle(), settings);
  const auto report = solver.solve(hoop.problem(), Start::kCold);
  ASSERT_TRUE(report) << report.error().describe();
  const double t_wp = FallingHoop::crossing_time();
  EXPECT_NEAR(hoop.waypoint.at(t_wp)[kPos + 2], 2.0, 1e-9);

  const Plan& plan = solver.plan();
  const Eigen::Vector3d miss = position_at(plan, t_wp) - position(hoop.waypoint.at(t_wp));
  EXPECT_LT(miss.norm(), 0.03) << miss.transpose();

  const State& at_crossing = plan.states[static_cast<std::size_t>(std::lround(t_wp / plan.dt))];
  const Eigen::Vector3d v = at_crossing.segment<3>(kVel);
  const Eigen::Vector3d normal = hoop.waypoint.params().normal;
  const double along = v.dot(normal);
  EXPECT_GT(along, 0.5 * hoop.waypoint.params().pass_speed);
  EXPECT_LT((v - along * normal).norm(), std::tan(10.0 * M_PI / 180.0) * along)
      << "velocity " << v.transpose() << " is more than 10 degrees off the normal";
}

// dJ/dα at α = 0 along the backward pass's step must be Σ lᵀ Q_u < 0: the feed-forward is a
// descent direction, and the backward pass's gradient is the true one.
TEST(SlqSolver, FeedForwardIsADescentDirection) {
  for (const bool moving : {false, true}) {
    const Fig2 fig;
    const FallingHoop hoop;
    SlqSolver solver(shipped_vehicle(), moving ? testing::sim_settings() : Fig2::settings());
    ASSERT_TRUE(solver.begin(moving ? hoop.problem() : fig.problem(), Start::kCold));
    solver.linearize();
    ASSERT_TRUE(solver.backward());
    const double predicted = solver.expected_first_order();
    const double eps = 1e-6;
    const double fd = (solver.rollout(eps) - solver.rollout(-eps)) / (2 * eps);
    EXPECT_LT(predicted, 0.0);
    EXPECT_LT(fd, 0.0);
    EXPECT_NEAR(fd, predicted, 1e-4 * std::abs(predicted)) << (moving ? "falling hoop" : "Fig. 2");
    EXPECT_LT(solver.rollout(1e-3), solver.nominal_cost());
  }
}

TEST(SlqSolver, InputsStayWithinLimitsAndAnUnreachableGoalSaturatesGracefully) {
  const model::QuadParams params = shipped_vehicle();
  SlqSettings settings = testing::sim_settings(10);
  settings.tolerance = 0.0;
  SlqSolver solver(params, settings);
  SlqProblem problem;
  problem.x0 = model::QuadModel::hover_state({0, 0, 1});
  problem.goal = model::QuadModel::hover_state({6, -4, 12});  // 11 m up in 3 s: too far
  const auto report = solver.solve(problem, Start::kCold);
  ASSERT_TRUE(report) << report.error().describe();
  const Plan& plan = solver.plan();
  double thrust_peak = 0.0;
  for (const Input& u : plan.inputs) {
    ASSERT_TRUE(u.allFinite());
    EXPECT_TRUE((u.array() >= solver.input_min().array()).all()) << u.transpose();
    EXPECT_TRUE((u.array() <= solver.input_max().array()).all()) << u.transpose();
    thrust_peak = std::max(thrust_peak, u[0]);
  }
  EXPECT_DOUBLE_EQ(thrust_peak, params.thrust_max) << "the climb must use all the thrust allowed";
  for (const State& x : plan.states) ASSERT_TRUE(x.allFinite());
  for (int i = 1; i <= report->iterations; ++i) {
    EXPECT_LE(report->cost[static_cast<std::size_t>(i)],
              report->cost[static_cast<std::size_t>(i - 1)]);
  }
  EXPECT_GT(position(plan.states.back())[2], 3.0) << "it climbs as far as it can";
}

// A weak vehicle (the thrust scale learned in hover) gets a plan within what it can give; the
// bound is kept between just above hover and the vehicle's thrust_max.
TEST(SlqSolver, AProblemsThrustBoundCapsThePlan) {
  const model::QuadParams params = shipped_vehicle();
  SlqSettings settings = testing::sim_settings(10);
  SlqSolver solver(params, settings);
  SlqProblem problem;
  problem.x0 = model::QuadModel::hover_state({0, 0, 1});
  problem.goal = model::QuadModel::hover_state({6, -4, 12});
  const auto peak = [&](double bound) {
    problem.thrust_max = bound;
    EXPECT_TRUE(solver.solve(problem, Start::kCold));
    double p = 0.0;
    for (const Input& u : solver.plan().inputs) p = std::max(p, u[0]);
    return p;
  };
  EXPECT_DOUBLE_EQ(peak(0.34), 0.34);
  EXPECT_DOUBLE_EQ(peak(0.0), params.thrust_max) << "0: the vehicle's own";
  EXPECT_DOUBLE_EQ(peak(1.0), params.thrust_max) << "never above the vehicle's";
  EXPECT_DOUBLE_EQ(peak(0.1), 1.01 * params.hover_thrust()) << "never below hover";
}

TEST(SlqSolver, WarmStartReachesTheConvergedCostInFewerIterations) {
  const FallingHoop hoop;
  SlqSettings settings = testing::sim_settings(30);
  settings.tolerance = 1e-9;
  SlqSolver solver(shipped_vehicle(), settings);
  ASSERT_TRUE(solver.solve(hoop.problem(), Start::kCold));

  // 0.2 s later, from where the plan said the quad would be, nudged as a real flight would be.
  SlqProblem later = hoop.problem();
  later.t0 = 0.2;
  later.x0 = solver.plan().states[20];
  later.x0[kPos + 1] += 0.02;
  later.x0[kVel + 0] -= 0.05;

  SlqSolver cold_solver(shipped_vehicle(), settings);
  const auto cold = cold_solver.solve(later, Start::kCold);
  const auto warm = solver.solve(later, Start::kWarm);
  ASSERT_TRUE(cold && warm);
  const double target = std::min(cold->final_cost, warm->final_cost) * (1 + 1e-3);
  auto iterations_to_reach = [&](const SolveReport& r) {
    for (int i = 0; i <= r.iterations; ++i) {
      if (r.cost[static_cast<std::size_t>(i)] <= target) return i;
    }
    return std::numeric_limits<int>::max();
  };
  EXPECT_LT(iterations_to_reach(*warm), iterations_to_reach(*cold))
      << "warm seed " << warm->cost[0] << ", cold seed " << cold->cost[0];
  EXPECT_LT(warm->cost[0], cold->cost[0]);
}

// The far start of the robustness suite (scenarios/suite/far_start.yaml, trial 0 of seed 1):
// the first plan, 2 m from the hoop, dashes at up to 68° of pitch. The next replan, 50 ms
// later from a quad still level (its loop had not caught up), was seeded with that plan's
// feedback, which tipped the model past the Euler singularity: every warm replan failed for
// 0.6 s and the quad flew the stale first plan. The two requests are the flight's own; a
// warm seed that diverges is now replaced by the cold one.
TEST(SlqSolver, AWarmSeedThatDivergesIsSeededColdInstead) {
  SlqSolver solver(shipped_vehicle(), testing::sim_settings(1));
  const auto waypoint = [](const Eigen::Vector3d& p, const Eigen::Vector3d& v, double t_anchor,
                           double t_wp, const Eigen::Vector3d& n) {
    ProjectileWaypoint::Params w;
    w.position = p;
    w.velocity = v;
    w.t_anchor = t_anchor;
    w.gravity = 9.81;
    w.t_wp = t_wp;
    w.normal = n;
    w.pass_speed = 1.5;
    w.velocity_match = 0.6;
    return ProjectileWaypoint(w);
  };
  const ProjectileWaypoint first_hoop =
      waypoint({0.01119753765390836, -0.22797457098868448, 1.5316337578646932},
               {0.077622018819917663, 0.18504665033939857, 4.0530265509566306}, 5.1833333333333336,
               5.8707257845179344, {0.99513175669261056, -0.098553471891552447, 0});
  SlqProblem first;
  first.t0 = 5.19;
  first.x0 << -2.0028319950600695, 0.001636924992882229, 2.0061606373501579, 0.0072681011726601612,
      -0.00041396953762161425, 0.0096382992457017397, -0.010040719064481968, 0.02524608239132696,
      -0.024090742448748682, 0.25305566788301109, -0.078083501581801384, 0.36813459015144245;
  first.goal = model::QuadModel::hover_state({1, 0, 2});
  first.waypoint = &first_hoop;
  first.thrust_max = 0.3998161027926313;
  ASSERT_TRUE(solver.solve(first, Start::kCold));

  const ProjectileWaypoint second_hoop =
      waypoint({0.01540177544277334, -0.21705532660107685, 1.737328996686047},
               {0.081285706017199394, 0.2081305314636322, 3.7612410162539347}, 5.2333333333333334,
               5.9224392415593785, {0.99428350935464038, -0.10677220155743117, 0});
  SlqProblem second = first;
  second.t0 = 5.24;
  second.x0 << -2.0035131630619691, 0.00085995532642144253, 2.0057808959145587,
      0.0056045265944314323, 0.012358312792942196, -0.0059569924372466863, -0.048118895627026884,
      0.0070560385358595717, -0.0037647997747937046, 0.25264722633704412, 0.33056622612614445,
      -0.24257565968779393;
  second.waypoint = &second_hoop;
  const auto warm = solver.solve(second, Start::kWarm);
  ASSERT_TRUE(warm) << warm.error().describe();
  EXPECT_TRUE(warm->warm_fell_back);
  for (const State& x : solver.plan().states) ASSERT_TRUE(x.allFinite());

  // An ordinary warm replan, from where the plan said the quad would be, stays warm.
  ASSERT_TRUE(solver.solve(first, Start::kCold));
  SlqProblem on_plan = first;
  on_plan.t0 = first.t0 + 0.05;
  on_plan.x0 = solver.plan().states[5];
  const auto ordinary = solver.solve(on_plan, Start::kWarm);
  ASSERT_TRUE(ordinary);
  EXPECT_FALSE(ordinary->warm_fell_back);
}

TEST(SlqSolver, SameInputsGiveTheSamePlanBitForBit) {
  const FallingHoop hoop;
  SlqSolver a(shipped_vehicle(), testing::sim_settings(3));
  SlqSolver b(shipped_vehicle(), testing::sim_settings(3));
  ASSERT_TRUE(a.solve(hoop.problem(), Start::kCold));
  ASSERT_TRUE(b.solve(hoop.problem(), Start::kCold));
  EXPECT_EQ(a.plan().states, b.plan().states);
  EXPECT_EQ(a.plan().inputs, b.plan().inputs);
  EXPECT_EQ(a.plan().cost, b.plan().cost);
}

class NonFiniteWaypoint final : public WaypointTrajectory {
 public:
  State at(double t) const override {
    State x = model::QuadModel::hover_state({0, 1, 2});
    if (t > 0.955) x[kPos] = std::numeric_limits<double>::quiet_NaN();
    return x;
  }
  double crossing_time() const override { return 1.0; }
};

TEST(SlqSolver, NonFiniteInputsAreErrorsNeverNanPlans) {
  const Fig2 fig;
  SlqSolver solver(shipped_vehicle(), Fig2::settings());
  ASSERT_TRUE(solver.solve(fig.problem(), Start::kCold));
  const Plan good = solver.plan();
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();

  SlqProblem p = fig.problem();
  p.x0[kEuler + 1] = nan;
  auto r = solver.solve(p, Start::kWarm);
  ASSERT_FALSE(r);
  EXPECT_EQ(r.error().code, SolveErrorCode::kNonFiniteState);
  EXPECT_EQ(r.error().describe(), "initial state x0[4] is nan");

  p = fig.problem();
  p.goal[kPos + 2] = inf;
  r = solver.solve(p, Start::kCold);
  ASSERT_FALSE(r);
  EXPECT_EQ(r.error().describe(), "goal[2] is inf");

  p = fig.problem();
  p.t0 = nan;
  EXPECT_EQ(solver.solve(p, Start::kCold).error().code, SolveErrorCode::kNonFiniteTime);

  const NonFiniteWaypoint bad_waypoint;
  p = fig.problem();
  p.waypoint = &bad_waypoint;
  r = solver.solve(p, Start::kCold);
  ASSERT_FALSE(r);
  EXPECT_EQ(r.error().code, SolveErrorCode::kNonFiniteWaypoint);
  EXPECT_EQ(r.error().index, 96) << "the first knot past t = 0.955 s";

  SlqWeights weights = Fig2::settings().weights;
  weights.w_p[kPos] = nan;
  const auto refused = solver.set_weights(weights);
  ASSERT_TRUE(refused.has_value());
  EXPECT_EQ(refused->index, 28);
  weights = Fig2::settings().weights;
  weights.r[1] = 0.0;
  EXPECT_TRUE(solver.set_weights(weights).has_value()) << "R must be positive definite";

  // None of that touched the last good plan.
  EXPECT_EQ(solver.plan().states, good.states);
  EXPECT_EQ(solver.plan().inputs, good.inputs);

  SlqSettings broken = Fig2::settings();
  broken.weights.q[0] = inf;
  EXPECT_THROW(SlqSolver(shipped_vehicle(), broken), std::invalid_argument);
}

// The solver's own knobs are the config's (planner.solver.*): left unset, the solver is not
// built, and the refusal carries the value.
TEST(SlqSolver, UnsetKnobsAreRefusedWithTheirValues) {
  const auto refusal = [](const SolverKnobs& knobs) -> std::string {
    SlqSettings settings = testing::sim_settings();
    settings.solver = knobs;
    try {
      SlqSolver solver(shipped_vehicle(), settings);
    } catch (const std::invalid_argument& e) {
      return e.what();
    }
    return "";
  };
  EXPECT_EQ(refusal(testing::sim_settings().solver), "");
  EXPECT_NE(refusal(SolverKnobs{}).find("line_search_steps = 0"), std::string::npos)
      << refusal(SolverKnobs{});
  SolverKnobs knobs = testing::sim_settings().solver;
  knobs.seed_position_error_limit = NAN;
  EXPECT_NE(refusal(knobs).find("seed_position_error_limit = nan"), std::string::npos)
      << refusal(knobs);
  knobs = testing::sim_settings().solver;
  knobs.regularization_max = NAN;
  EXPECT_NE(refusal(knobs).find("regularization_max = nan"), std::string::npos) << refusal(knobs);
  knobs = testing::sim_settings().solver;
  knobs.regularization_growth = NAN;
  EXPECT_NE(refusal(knobs).find("regularization_growth = nan"), std::string::npos)
      << refusal(knobs);
}

TEST(SlqSolver, SetWeightsRetunesWithoutRebuilding) {
  const Fig2 fig;
  SlqSolver solver(shipped_vehicle(), Fig2::settings());
  SlqWeights loose = Fig2::settings().weights;
  loose.w_p *= 1e-3;
  ASSERT_FALSE(solver.set_weights(loose).has_value());
  ASSERT_TRUE(solver.solve(fig.problem(), Start::kCold));
  EXPECT_GT((position_at(solver.plan(), 1.0) - position(fig.waypoint.at(1.0))).norm(), 0.2)
      << "a waypoint weighted a thousandth as much is no longer met";
}

}  // namespace
}  // namespace hoop::slq
