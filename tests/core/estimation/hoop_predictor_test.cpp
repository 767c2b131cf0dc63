#include "core/estimation/hoop_predictor.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "core/estimation/velocity_observer.hpp"

namespace hoop::estimation {
namespace {

using Eigen::Vector3d;

constexpr double kG = 9.81;

// The settings have no numbers of their own (the config's are the ones): these tests' own.
HoopPredictorSettings settings() {
  HoopPredictorSettings s;
  s.gravity = kG;
  s.horizontal_velocity_factor = 1.0;
  s.passage_height = 2.0;
  s.pass_speed = 1.5;
  s.velocity_match = 0.0;
  return s;
}

// A setting left unset is refused, naming it.
TEST(HoopPredictor, RefusesEachSettingLeftUnset) {
  EXPECT_NO_THROW(HoopPredictor{settings()});
  const auto refusal = [](HoopPredictorSettings s) -> std::string {
    try {
      HoopPredictor p(s);
    } catch (const std::invalid_argument& e) {
      return e.what();
    }
    return "";
  };
  HoopPredictorSettings s = settings();
  s.gravity = NAN;
  EXPECT_NE(refusal(s).find("gravity = nan"), std::string::npos) << refusal(s);
  s = settings();
  s.horizontal_velocity_factor = NAN;
  EXPECT_NE(refusal(s).find("horizontal_velocity_factor = nan"), std::string::npos) << refusal(s);
  s = settings();
  s.passage_height = NAN;
  EXPECT_NE(refusal(s).find("passage_height = nan"), std::string::npos) << refusal(s);
  s = settings();
  s.velocity_match = NAN;
  EXPECT_NE(refusal(s).find("velocity_match = nan"), std::string::npos) << refusal(s);
  EXPECT_NE(refusal(HoopPredictorSettings{}).find("gravity = nan"), std::string::npos);
}

Vector3d projectile(const Vector3d& p0, const Vector3d& v0, double t) {
  return p0 + v0 * t - Vector3d(0, 0, 0.5 * kG * t * t);
}

TEST(HoopPredictor, ExactProjectileGivesTheExactCrossing) {
  const HoopPredictor predictor(settings());
  const Vector3d p0(0.1, -0.2, 1.1), v0(0.3, 0.1, 6.0);
  for (const double t : {0.0, 0.2, 0.5, 0.7}) {
    const HoopObservation o{t, projectile(p0, v0, t), v0 - Vector3d(0, 0, kG * t), {1, 0, 0}};
    const auto p = predictor.predict(o);
    ASSERT_TRUE(p) << t;
    // Where the launch says it crosses 2 m on the way down.
    const double t_true = (6.0 + std::sqrt(36.0 - 2 * kG * (2.0 - 1.1))) / kG;
    EXPECT_NEAR(p->t_wp, t_true, 1e-12);
    const slq::ProjectileWaypoint waypoint(*p);
    EXPECT_LT((waypoint.at(t_true).head<3>() - projectile(p0, v0, t_true)).norm(), 1e-12);
    EXPECT_NEAR(waypoint.at(p->t_wp)[2], 2.0, 1e-12);
  }
}

TEST(HoopPredictor, NoCrossingWhenTheHoopStaysLowOrHasPassed) {
  const HoopPredictor predictor(settings());
  // Apex at 1.1 + 1.5²/(2g) ≈ 1.21 m: never reaches 2 m.
  EXPECT_FALSE(predictor.predict({0.0, {0, 0, 1.1}, {0, 0, 1.5}, {1, 0, 0}}));
  // At 1.8 m falling: the crossing of 2 m was in the past.
  EXPECT_FALSE(predictor.predict({0.0, {0, 0, 1.8}, {0, 0, -2.0}, {1, 0, 0}}));
  EXPECT_FALSE(predictor.predict({0.0, {0, 0, NAN}, {0, 0, 5.0}, {1, 0, 0}}));
}

TEST(HoopPredictor, HorizontalVelocityFactorScalesOnlyTheHorizontal) {
  HoopPredictorSettings s = settings();
  s.horizontal_velocity_factor = 0.5;
  const auto p = HoopPredictor(s).predict({0.0, {0, 0, 1.5}, {1.0, -0.4, 5.0}, {1, 0, 0}});
  ASSERT_TRUE(p);
  EXPECT_EQ(p->velocity, Vector3d(0.5, -0.2, 5.0));
}

TEST(HoopPredictor, WaypointMatchesTheConfiguredShareOfTheHoopsFall) {
  HoopPredictorSettings s = settings();
  s.velocity_match = 0.4;
  const auto p = HoopPredictor(s).predict({0.0, {0, 0, 1.5}, {0.0, 0.0, 5.0}, {1, 0, 0}});
  ASSERT_TRUE(p);
  EXPECT_EQ(p->velocity_match, 0.4);
  // At the crossing the hoop falls at v_z(t_wp); the waypoint asks for 0.4 of that.
  const double vz = 5.0 - kG * p->t_wp;
  EXPECT_NEAR(slq::ProjectileWaypoint(*p).at(p->t_wp)[8], 0.4 * vz, 1e-12);
  s.velocity_match = 1.2;
  EXPECT_THROW(HoopPredictor{s}, std::invalid_argument);
}

TEST(HoopPredictor, NormalComesFromTheOrientationFacingTheTravel) {
  const HoopPredictor predictor(settings());
  const Vector3d tilted(-std::cos(0.3), -std::sin(0.3), 0.2);  // facing backwards, tipped
  const auto p = predictor.predict({0.0, {0, 0, 1.5}, {0, 0, 5.0}, tilted});
  ASSERT_TRUE(p);
  EXPECT_NEAR(p->normal.norm(), 1.0, 1e-12);
  EXPECT_NEAR(p->normal[2], 0.0, 1e-12);
  EXPECT_GT(p->normal[0], 0.9) << "flipped to point along the travel";
  EXPECT_NEAR(std::atan2(p->normal[1], p->normal[0]), 0.3, 1e-12);
  // A hoop lying flat gives no usable normal: the travel direction stands in.
  const auto flat = predictor.predict({0.0, {0, 0, 1.5}, {0, 0, 5.0}, {0.01, 0, 1}});
  ASSERT_TRUE(flat);
  EXPECT_EQ(flat->normal, Vector3d(1, 0, 0));
}

// Noisy mocap at 120 Hz through the 10 Hz observer: the prediction at the paper's start
// threshold (1.5 m, rising) places the crossing within a few centimetres and milliseconds once
// the observer's lag is taken out; without that it is several times worse.
TEST(HoopPredictor, NoisyObservationsStillPredictTheCrossing) {
  std::mt19937 rng(4);
  std::normal_distribution<double> noise(0.0, 0.0005);
  const double cutoff = 10.0;
  const Vector3d p0(0, 0, 1.1), v0(0.2, 0, std::sqrt(2 * kG * (2.5 - 1.1)));
  const double t_true = (v0[2] + std::sqrt(v0[2] * v0[2] - 2 * kG * (2.0 - 1.1))) / kG;
  VelocityObserver observer(cutoff, 0.1);
  double t = 0.0;
  for (; projectile(p0, v0, t)[2] < 1.5 || t < 0.03; t += 1.0 / 120) {
    const Vector3d p = projectile(p0, v0, t);
    observer.update(t, p + Vector3d(noise(rng), noise(rng), noise(rng)));
  }
  ASSERT_TRUE(observer.valid());
  const HoopObservation seen{
      observer.last_time(), observer.value(), observer.velocity(), {1, 0, 0}};
  auto miss = [&](double lag) {
    HoopPredictorSettings s = settings();
    s.velocity_lag = lag;
    const auto p = HoopPredictor(s).predict(seen);
    EXPECT_TRUE(p);
    return std::pair{
        std::abs(p->t_wp - t_true),
        (slq::ProjectileWaypoint(*p).at(t_true).head<3>() - projectile(p0, v0, t_true)).norm()};
  };
  const auto [time_error, position_error] = miss(1.0 / (2 * M_PI * cutoff));
  const auto [raw_time_error, raw_position_error] = miss(0.0);
  EXPECT_LT(time_error, 0.01);
  EXPECT_LT(position_error, 0.03);
  EXPECT_GT(raw_position_error, 3 * position_error) << "the lag is what the compensation removes";
  EXPECT_GT(raw_time_error, 0.02);
}

}  // namespace
}  // namespace hoop::estimation
