// `hoopsim replay` (tools/hoopsim/flight_replay.hpp): a flight log, as hoopd writes it, played
// back into the states, the plans and what they expected of the hoop, the tracking error, the
// commands' extremes and the end.

#include "tools/hoopsim/flight_replay.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>

#include "daemon/flight_log_columns.hpp"

namespace hoop::tools {
namespace {

using daemon::TelemetryRow;
using trial::State;

constexpr double kG = 9.81;

// A hoop falling from 2.5 m at rest at t = 1.0: where the fit sees it (drop: that much lower).
flight::Vec3 hoop_at(double t, double drop = 0.0) {
  return {0, 0, 2.5 - 0.5 * kG * (t - 1.0) * (t - 1.0) - drop};
}

// A short flight at 80 rows a second: Hovering to 1.0 s, Tracking to 1.2 s with plans 1 and 2,
// Committed to 1.4 s, Landing to 1.5 s, then Disarmed. The quad's estimate is 3 cm from its
// reference in x while Tracking, 4 cm while Committed.
daemon::FlightLog flight() {
  std::string text = daemon::flight_log_header();
  for (int i = 0; i <= 80; ++i) {
    const double t = 0.5 + 0.0125 * i;
    TelemetryRow row;
    row.t = t;
    row.state = t < 1.0   ? State::kHovering
                : t < 1.2 ? State::kTracking
                : t < 1.4 ? State::kCommitted
                : t < 1.5 ? State::kLanding
                          : State::kDisarmed;
    auto& d = row.decisions;
    if (row.state != State::kDisarmed) {
      d.reference_position = {-1, 0, 2};
      const double off = row.state == State::kTracking    ? 0.03
                         : row.state == State::kCommitted ? 0.04
                                                          : 0.0;
      d.quad_position = {-1 + off, 0, 2};
    }
    if (t >= 1.0) {
      d.hoop_position = hoop_at(t);
      d.hoop_velocity = {0, 0, -kG * (t - 1.0)};
    }
    if (t >= 1.0 && t < 1.4) {
      // Plan 1 expects the hoop 5 cm low at 1.3 s; plan 2 exactly where it will be at 1.355 s.
      d.plan = t < 1.1 ? 1 : 2;
      d.replans = t < 1.1 ? 1 : 3;
      d.t_wp = t < 1.1 ? 1.3 : 1.355;
      d.predicted_centre = t < 1.1 ? hoop_at(1.3, 0.05) : hoop_at(1.355);
    }
    d.command.roll = row.state == State::kTracking ? 0.3 : 0.0;
    d.command.pitch = row.state == State::kTracking ? 0.4 : 0.0;
    row.setpoint.thrust = row.state == State::kTracking && t > 1.1 ? 60000 : 40000;
    d.link_alive = true;
    d.battery_v = 3.9;
    d.outliers = t > 1.3 ? 2 : 0;
    if (row.state == State::kLanding || row.state == State::kDisarmed) {
      d.last_fault = flight::Fault::kGeofence;
    }
    text += daemon::flight_log_row(row);
  }
  auto log = daemon::FlightLog::parse(text, "flight.csv");
  if (!log) throw std::runtime_error(log.error().message);
  return std::move(log).value();
}

TEST(FlightReplay, TheStatesComeBackInOrderWithTheirTimes) {
  const FlightReplay f = replay(flight(), kG);
  EXPECT_EQ(f.rows, 81u);
  EXPECT_DOUBLE_EQ(f.t_first, 0.5);
  EXPECT_DOUBLE_EQ(f.t_last, 1.5);
  ASSERT_EQ(f.states.size(), 5u);
  const char* order[] = {"Hovering", "Tracking", "Committed", "Landing", "Disarmed"};
  for (int i = 0; i < 5; ++i) EXPECT_EQ(f.states[i].state, order[i]);
  EXPECT_NEAR(f.states[1].from, 1.0, 1e-9);
  EXPECT_NEAR(f.states[1].to, 1.2, 1e-9) << "until Committed's first row";
  EXPECT_NEAR(f.states[4].to, 1.5, 1e-9) << "the last state: to the last row";
  EXPECT_EQ(f.last_state, "Disarmed");
  EXPECT_EQ(f.last_fault, "geofence");
  EXPECT_TRUE(f.link_alive_at_end);
  EXPECT_DOUBLE_EQ(f.battery_at_end, 3.9);
  EXPECT_EQ(f.outliers, 2);
}

TEST(FlightReplay, EachPlanIsSetAgainstWhatTheHoopsFitThenSaw) {
  const FlightReplay f = replay(flight(), kG);
  ASSERT_EQ(f.plans.size(), 2u);
  EXPECT_EQ(f.plans[0].number, 1);
  EXPECT_NEAR(f.plans[0].first_t, 1.0, 1e-9);
  EXPECT_EQ(f.plans[0].replans, 1);
  EXPECT_NEAR(f.plans[0].t_wp, 1.3, 1e-9);
  EXPECT_NEAR(f.plans[0].forecast_error(), 0.05, 1e-3) << "it expected the hoop 5 cm low";
  EXPECT_EQ(f.plans[1].number, 2);
  EXPECT_NEAR(f.plans[1].forecast_error(), 0.0, 1e-3)
      << "1.355 s lies between rows (1.35 and 1.3625): the fit is carried to it on its velocity "
         "and gravity";
  EXPECT_THAT(describe(f), ::testing::HasSubstr("plan 1 from 1.000 s (replan 1): crossing at "
                                                "1.300 s"));
}

TEST(FlightReplay, TrackingErrorAndCommandsAreMeasuredPerState) {
  const FlightReplay f = replay(flight(), kG);
  ASSERT_GE(f.tracking.size(), 3u);
  EXPECT_EQ(f.tracking[0].state, "Hovering");
  EXPECT_NEAR(f.tracking[0].max, 0.0, 1e-9);
  EXPECT_EQ(f.tracking[1].state, "Tracking");
  EXPECT_NEAR(f.tracking[1].rms, 0.03, 1e-4);
  EXPECT_NEAR(f.tracking[1].max, 0.03, 1e-4);
  EXPECT_EQ(f.tracking[1].rows, 16);
  EXPECT_EQ(f.tracking[2].state, "Committed");
  EXPECT_NEAR(f.tracking[2].rms, 0.04, 1e-4);
  // Roll 0.3 and pitch 0.4 rad: the body's z is acos(cos 0.3 cos 0.4) from the vertical.
  EXPECT_NEAR(f.max_tilt_deg, std::acos(std::cos(0.3) * std::cos(0.4)) * 180 / M_PI, 0.01);
  EXPECT_EQ(f.max_thrust, 60000);
  EXPECT_EQ(f.rows_at_thrust_cap, 7) << "Tracking after 1.1 s";
}

TEST(FlightReplay, AHeaderOnlyLogSaysSo) {
  const auto log = daemon::FlightLog::parse(daemon::flight_log_header(), "empty.csv");
  ASSERT_TRUE(log);
  const FlightReplay f = replay(*log, kG);
  EXPECT_EQ(f.rows, 0u);
  EXPECT_THAT(describe(f), ::testing::HasSubstr("no rows"));
}

}  // namespace
}  // namespace hoop::tools
