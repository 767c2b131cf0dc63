// The injected fault's timeline and the classification of how a flight ended
// (core/sim/fault_injection.hpp).

#include "core/sim/fault_injection.hpp"

#include <gtest/gtest.h>

namespace hoop::sim {
namespace {

using trial::State;

TEST(FaultInjection, NothingHappensUntilTheReleaseIsKnown) {
  FaultInjection f({InjectedFault::kLinkLoss, 0.3, 0.4, 3.3}, 0.25);
  EXPECT_TRUE(f.active());
  EXPECT_FALSE(f.scheduled());
  EXPECT_FALSE(f.begun(100.0));
  EXPECT_FALSE(f.link_cut(100.0));
  EXPECT_FALSE(FaultInjection({}, 0.25).active());
}

TEST(FaultInjection, ALinkLossCutsAtOnceAndIsReportedAfterTheLinkLossTime) {
  FaultInjection f({InjectedFault::kLinkLoss, 0.3, 0.4, 3.3}, 0.25);
  f.schedule(2.0);
  EXPECT_DOUBLE_EQ(f.begins(), 2.3);
  EXPECT_FALSE(f.link_cut(2.29));
  EXPECT_TRUE(f.link_cut(2.3));
  EXPECT_FALSE(f.link_reported_down(2.54)) << "the link has heard nothing for only 0.24 s";
  EXPECT_TRUE(f.link_reported_down(2.56));
  EXPECT_TRUE(f.link_cut(2.69));
  EXPECT_FALSE(f.link_cut(2.7)) << "0.4 s later the link is back";
  EXPECT_FALSE(f.link_reported_down(2.7));
  EXPECT_FALSE(f.mocap_blocked(2.5));
  EXPECT_FALSE(f.battery_low(2.5));
}

TEST(FaultInjection, MocapAndBatteryFaultsTouchOnlyTheirOwnInput) {
  FaultInjection mocap({InjectedFault::kMocapStale, -0.2, 1000, 3.3}, 0.25);
  mocap.schedule(1.0);
  EXPECT_TRUE(mocap.mocap_blocked(0.8)) << "before the release: in the hover";
  EXPECT_FALSE(mocap.link_cut(0.9));
  FaultInjection battery({InjectedFault::kLowBattery, 0.0, 0.5, 3.1}, 0.25);
  battery.schedule(1.0);
  EXPECT_FALSE(battery.battery_low(0.99));
  EXPECT_TRUE(battery.battery_low(5.0)) << "a battery does not recharge: duration is moot";
  EXPECT_EQ(battery.battery_v(), 3.1);
  EXPECT_FALSE(battery.mocap_blocked(1.2));
}

TEST(FaultInjection, AFlightEndsLandedStoppedFellOrStillFlying) {
  const auto none = flight::Fault::kNone;
  EXPECT_EQ(classify(State::kDisarmed, false, 0.4, flight::Fault::kLinkLost),
            FailsafeOutcome::kLanded);
  EXPECT_EQ(classify(State::kEmergency, false, 1.9, flight::Fault::kBlindDescentEnded),
            FailsafeOutcome::kStopped);
  EXPECT_EQ(classify(State::kEmergency, false, 5.0, flight::Fault::kGeofence),
            FailsafeOutcome::kFell)
      << "a fall the daemon then stopped is still a fall";
  EXPECT_EQ(classify(State::kDisarmed, false, 0.3, flight::Fault::kFell), FailsafeOutcome::kFell);
  EXPECT_EQ(classify(State::kTracking, true, 0.0, none), FailsafeOutcome::kFell) << "a crash";
  EXPECT_EQ(classify(State::kHovering, false, 0.0, none), FailsafeOutcome::kKeptFlying);
  EXPECT_EQ(classify(State::kLanding, false, 0.0, none), FailsafeOutcome::kKeptFlying);
  EXPECT_EQ(to_string(FailsafeOutcome::kKeptFlying), "kept_flying");
  EXPECT_EQ(to_string(InjectedFault::kMocapStale), "mocap_stale");
}

}  // namespace
}  // namespace hoop::sim
