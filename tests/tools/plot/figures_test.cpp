#include "tools/hoopsim/plot/figures.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "config/loader.hpp"
#include "config/planner_settings.hpp"
#include "config/runtime_settings.hpp"
#include "config/scenario_loader.hpp"
#include "daemon/virtual_trial.hpp"
#include "tests/tools/plot/paper_sized.hpp"
#include "tests/tools/plot/raster.hpp"
#include "tools/hoopsim/plot/side_view.hpp"
#include "tools/hoopsim/plot/titles.hpp"

namespace hoop::plot {
namespace {

using testing::paper_sized;

constexpr Rgb kWhite{255, 255, 255};

sim::TrialResult crossing(int index, sim::Outcome outcome, double across, double up) {
  sim::TrialResult t;
  t.index = index;
  t.score.outcome = outcome;
  t.score.crossed = true;
  t.score.point = {across, up};
  t.score.error = std::hypot(across, up);
  return t;
}

using testing::pixels;
using testing::Raster;

Rgb at(const Raster& img, Point p) {
  return img.at(p);
}

// A thin stroke of colour c passes through p: of the pixels at and beside p across a
// horizontal stroke, one is c mixed with at most a third of white (a 1.5 px line covers at
// least 0.75 of one pixel wherever its centre line falls); mixed, not another colour: every
// channel far from white has the same share of it.
bool stroked(const Raster& img, Point p, Rgb c) {
  for (int dy = -1; dy <= 1; ++dy) {
    const Rgb got = img.at({p.x, p.y + dy});
    double lo = 1.0, hi = -1.0;
    for (const auto& [g, want] : {std::pair{got.r, c.r}, {got.g, c.g}, {got.b, c.b}}) {
      // A channel near white's says little about the share (one level is a large part of it).
      if (255 - want < 40) {
        if (g + 2 < want) lo = -1.0;
        continue;
      }
      const double white = (g - want) / (255.0 - want);
      lo = std::min(lo, white);
      hi = std::max(hi, white);
    }
    if (lo >= -0.05 && hi <= 1.0 / 3 && hi - lo <= 0.15) return true;
  }
  return false;
}

// White or the light grey of the grid: nothing drawn there.
bool empty(Rgb c) {
  return c.r == c.g && c.g == c.b && c.r >= 225;
}

// Which of red, green and blue is strongest, as a letter.
char dominant(Rgb c) {
  if (c.g > c.r && c.g > c.b) return 'g';
  if (c.b > c.r && c.b > c.g) return 'b';
  if (c.r > c.g && c.r > c.b) return 'r';
  return '-';
}

TEST(CrossingsFigure, MarksEachCrossingPointInItsOutcomesColour) {
  sim::Scenario sc = paper_sized();
  sc.name = "unit";
  sim::TrialResult never;
  never.score.outcome = sim::Outcome::kMiss;  // not crossed: no point
  const std::vector<sim::TrialResult> trials{crossing(0, sim::Outcome::kClean, 0.10, -0.05),
                                             crossing(1, sim::Outcome::kMiss, -0.55, 0.30), never};
  const auto stats = tools::statistics(trials, {});
  const Raster img = pixels(crossings_figure(sc, trials, stats));
  ASSERT_TRUE(img.ok()) << img.error();
  EXPECT_EQ(img.width(), 1160);
  EXPECT_EQ(img.height(), 810);

  const Axes axes = crossings_axes(sc, trials);
  EXPECT_DOUBLE_EQ(axes.x().span(), axes.y().span());  // equal aspect on a square area
  EXPECT_GE(axes.x().hi, 55 * 1.05 - 1e-9);            // the miss is in view
  EXPECT_EQ(dominant(at(img, axes.pixel(10, -5))), 'g');
  EXPECT_EQ(dominant(at(img, axes.pixel(-55, 30))), 'b');
  EXPECT_EQ(at(img, axes.pixel(0, 44)), (Rgb{70, 70, 70}));  // on the ring
  EXPECT_EQ(at(img, axes.pixel(15, 25)), kWhite);            // inside it, no crossing there
}

// Dark pixels in [x0, x1) x [y0, y1).
int ink(const Raster& img, int x0, int y0, int x1, int y1) {
  int n = 0;
  for (int y = y0; y < y1; ++y) {
    for (int x = x0; x < x1; ++x) n += img.at(x, y).r < 100 && img.at(x, y).g < 100;
  }
  return n;
}

TEST(CrossingsFigure, TitlesAndLegendAreWrittenAndALongNameFits) {
  sim::Scenario sc = paper_sized();
  sc.name = std::string(300, 'n');  // far wider than the figure at any size
  const std::vector<sim::TrialResult> trials{crossing(0, sim::Outcome::kClean, 0.1, 0.0)};
  const Raster img = pixels(crossings_figure(sc, trials, tools::statistics(trials, {})));
  const Axes axes = crossings_axes(sc, trials);
  const int x0 = axes.area().x, right = img.width() - 24;
  EXPECT_GT(ink(img, x0, kTitleY - 20, x0 + 100, kTitleY + 6), 100) << "the title";
  EXPECT_GT(ink(img, right - 200, kTitleY - 20, right, kTitleY + 6), 100) << "the cut name";
  EXPECT_EQ(ink(img, right, 0, img.width(), kTitleY + 6), 0) << "nothing past the margin";
  EXPECT_GT(ink(img, x0, kSubtitleY - 14, x0 + 100, kSubtitleY + 4), 50) << "the subtitle";
  EXPECT_GT(ink(img, axes.area().right() + 30, axes.area().y, img.width(), axes.area().y + 30), 50)
      << "the legend's heading";
}

TEST(CrossingsFigure, FarMissesDoNotShrinkTheHoopBeyondTwoAndAHalfRadii) {
  sim::Scenario sc = paper_sized();
  const std::vector<sim::TrialResult> trials{crossing(0, sim::Outcome::kMiss, 3.0, 0.0)};
  EXPECT_NEAR(crossings_axes(sc, trials).x().hi, 2.5 * 44, 1e-9);
}

// A made-up trial: the quad along x at 2 m, the hoop up and down at x = 0, two plans.
sim::TrialRecording recording() {
  sim::TrialRecording rec;
  for (int k = 0; k <= 200; ++k) {
    const double t = k * 0.01;
    rec.quad.push_back({t, Eigen::Vector3d(-1 + t, 0, 2)});
    rec.hoop.push_back({t, Eigen::Vector3d(0, 0, 1.2 + 2.5 * t - 1.5 * t * t)});
  }
  for (int i = 0; i < 2; ++i) {
    sim::ReplanRecord r;
    r.t = 0.2 + 0.1 * i;
    r.t_wp = 1.0;
    r.predicted_hoop = Eigen::Vector3d(0.1 * (1 - i), 0, 2.0);
    for (int k = 0; k <= 30; ++k) {
      r.path.push_back({r.t + 0.1 * k, Eigen::Vector3d(-0.8 + 0.07 * k, 0, 1.9 - 0.1 * i)});
    }
    rec.replans.push_back(r);
  }
  return rec;
}

TEST(ReplansFigure, DrawsPlansPredictionsAndTruePathsWhereTheyAre) {
  sim::Scenario sc = paper_sized();
  sc.name = "unit";
  sc.quad.start = {-1, 0, 2};
  sc.quad.goal = {1, 0, 2};
  sim::TrialResult trial = crossing(4, sim::Outcome::kClean, 0.02, 0.0);
  trial.score.time = 1.0;
  const sim::TrialRecording rec = recording();
  const Raster img = pixels(replans_figure(sc, trial, rec));
  ASSERT_TRUE(img.ok()) << img.error();
  EXPECT_EQ(img.width(), 1240);
  EXPECT_EQ(img.height(), 780);

  const Axes axes = replans_axes(sc, trial, rec);
  EXPECT_EQ(at(img, axes.pixel(-0.5, 2.0)), (Rgb{0, 0, 0}));          // quad, over the passage
  EXPECT_EQ(at(img, axes.pixel(0.0, 1.5)), SideView::kHoop);          // hoop on its way up
  EXPECT_TRUE(stroked(img, axes.pixel(-0.45, 1.9), plan_ramp(0.0)));  // first plan
  EXPECT_TRUE(stroked(img, axes.pixel(-0.45, 1.8), plan_ramp(1.0)));  // last plan
  EXPECT_EQ(at(img, axes.pixel(0.0, 2.0)), plan_ramp(1.0));           // its prediction
  EXPECT_FALSE(empty(at(img, axes.pixel(0.1, 2.0))));                 // the first one's
  EXPECT_TRUE(empty(at(img, axes.pixel(-0.45, 2.15))));               // above it all
}

TEST(ReplansFigure, SideViewFollowsStartToGoal) {
  sim::Scenario sc = paper_sized();
  sc.quad.start = {0, -1, 1};
  sc.quad.goal = {0, 3, 2};
  sim::TrialRecording rec;
  const SideView view(sc, rec);
  EXPECT_NEAR((view.along - Eigen::Vector3d::UnitY()).norm(), 0, 1e-12);
  EXPECT_EQ(view.horizontal_label(), "y (m)");
  sc.quad.goal = {1, 0, 1};
  EXPECT_EQ(SideView(sc, rec).horizontal_label(), "along start -> goal (m)");
}

TEST(ReplansFigure, PositionsBetweenSamplesAreInterpolated) {
  const std::vector<sim::TimedPoint> path{{0.0, Eigen::Vector3d(0, 0, 0)},
                                          {1.0, Eigen::Vector3d(2, 0, 4)}};
  EXPECT_NEAR((*position_at(path, 0.25) - Eigen::Vector3d(0.5, 0, 1)).norm(), 0, 1e-12);
  EXPECT_FALSE(position_at(path, 1.5).has_value());
  EXPECT_FALSE(position_at({}, 0.0).has_value());
}

// hoopsim draws Fig. 10 by flying the chosen trial again with a recording: that is only right
// if recording changes nothing and the re-run is the same trial.
TEST(ReplansFigure, ARecordedReRunIsTheSameTrial) {
  const auto config = config::load_embedded_sim_config();
  ASSERT_TRUE(config);
  const auto sc =
      config::load_scenario_file(std::string(HOOP_SOURCE_DIR) + "/scenarios/paper.yaml");
  ASSERT_TRUE(sc) << sc.error().front().to_string();
  const auto settings = config::pipeline_settings(*config);
  const auto rotors = config::rotor_params(config->vehicle);
  const daemon::TrialOptions options = daemon::TrialOptions(config::trial_settings(*config));
  const sim::TrialResult plain = daemon::run_trial(*sc, settings, rotors, 1, 2, options);
  sim::TrialRecording rec;
  daemon::TrialOptions recorded = options;
  recorded.recording = &rec;
  const sim::TrialResult again = daemon::run_trial(*sc, settings, rotors, 1, 2, recorded);
  EXPECT_EQ(again.score.outcome, plain.score.outcome);
  EXPECT_EQ(again.score.point, plain.score.point);
  EXPECT_EQ(again.replans, plain.replans);
  ASSERT_FALSE(rec.replans.empty());
  EXPECT_LE(static_cast<int>(rec.replans.size()), plain.replans);
  EXPECT_FALSE(rec.quad.empty());
  EXPECT_FALSE(rec.hoop.empty());

  const Raster img = pixels(replans_figure(*sc, again, rec));
  const Axes axes = replans_axes(*sc, again, rec);
  const Point last =
      axes.pixel(rec.replans.back().predicted_hoop.x(), rec.replans.back().predicted_hoop.z());
  EXPECT_EQ(at(img, last), plan_ramp(1.0));
}

}  // namespace
}  // namespace hoop::plot
