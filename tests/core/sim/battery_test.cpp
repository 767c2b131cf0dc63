// The simulated LiPo (core/sim/battery.hpp): sag under load, discharge over a flight.

#include "core/sim/battery.hpp"

#include <gtest/gtest.h>

namespace hoop::sim {
namespace {

constexpr std::array<double, 4> kHover{0.0785, 0.0785, 0.0785, 0.0785};  // 32 g

TEST(Battery, AHoverSagsAFullCellByAboutFourTenthsOfAVolt) {
  Battery b;
  EXPECT_DOUBLE_EQ(b.voltage(), 4.2);
  b.advance(0.001, kHover);
  EXPECT_NEAR(b.voltage(), 3.8, 0.03);
  EXPECT_NEAR(b.current(), 2.0, 0.1);
  b.advance(0.001, {0, 0, 0, 0});
  EXPECT_NEAR(b.voltage(), 4.2, 1e-4) << "no load, no sag";
}

TEST(Battery, AMinuteOfHoverDrawsAboutAnEighthOfTheCharge) {
  Battery b;
  for (int i = 0; i < 60000; ++i) b.advance(0.001, kHover);
  // 2 A for 60 s is 33 mAh of 250.
  EXPECT_NEAR(b.charge(), 1.0 - 2.0 * 60 / 3600 / 0.25, 0.02);
  EXPECT_LT(b.voltage(), 3.8);
}

TEST(Battery, AFlatterCellSagsMoreUnderTheSameLoad) {
  Battery full(BatteryParams{}, 1.0), half(BatteryParams{}, 0.5);
  full.advance(0.001, kHover);
  half.advance(0.001, kHover);
  EXPECT_GT(Battery::open_circuit_voltage(1.0) - full.voltage(), 0.3);
  EXPECT_GT(Battery::open_circuit_voltage(0.5) - half.voltage(),
            Battery::open_circuit_voltage(1.0) - full.voltage());
}

}  // namespace
}  // namespace hoop::sim
