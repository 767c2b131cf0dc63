#include "daemon/service/watchdog_gate.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <stdexcept>

namespace hoop::daemon {
namespace {

constexpr double kPeriod = 0.01;        // 100 Hz control loop
constexpr double kStale = 3 * kPeriod;  // the gate's staleness
constexpr double kPoll = 0.5;           // WatchdogSec=2, polled at a quarter of it

// A control loop under test: ticks at kPeriod while running, and the main thread's poll.
struct Loop {
  LoopHeartbeat heartbeat;
  double clock = 0.0;

  // Advances the clock by `seconds`, ticking throughout when `running`.
  void run_for(double seconds, bool running) {
    const double end = clock + seconds;
    while (clock + kPeriod <= end + 1e-12) {
      clock += kPeriod;
      if (running) heartbeat.beat(clock);
    }
    clock = end;
  }
};

TEST(WatchdogGate, PingsWhileTheLoopTicks) {
  Loop loop;
  WatchdogGate gate(kStale);
  for (int i = 0; i < 10; ++i) {
    loop.run_for(kPoll, true);
    EXPECT_TRUE(gate.should_ping(loop.clock, loop.heartbeat)) << "poll " << i;
  }
}

TEST(WatchdogGate, ALoopThatStopsStopsThePings) {
  Loop loop;
  WatchdogGate gate(kStale);
  loop.run_for(kPoll, true);
  EXPECT_TRUE(gate.should_ping(loop.clock, loop.heartbeat));
  // Stuck for longer than WatchdogSec: not one ping, so systemd's watchdog fires.
  for (int i = 0; i < 6; ++i) {
    loop.run_for(kPoll, false);
    EXPECT_FALSE(gate.should_ping(loop.clock, loop.heartbeat)) << "poll " << i;
  }
}

TEST(WatchdogGate, ALoopThatResumesResumesThePings) {
  Loop loop;
  WatchdogGate gate(kStale);
  loop.run_for(kPoll, true);
  EXPECT_TRUE(gate.should_ping(loop.clock, loop.heartbeat));
  loop.run_for(kPoll, false);
  EXPECT_FALSE(gate.should_ping(loop.clock, loop.heartbeat));
  loop.run_for(kPoll, true);
  EXPECT_TRUE(gate.should_ping(loop.clock, loop.heartbeat));
  loop.run_for(kPoll, true);
  EXPECT_TRUE(gate.should_ping(loop.clock, loop.heartbeat));
}

TEST(WatchdogGate, ALoopThatNeverTickedIsNotAlive) {
  WatchdogGate gate(kStale);
  EXPECT_FALSE(gate.should_ping(1.0, 0, 0.0));
}

TEST(WatchdogGate, AHeartbeatThatDidNotMoveGetsNoSecondPing) {
  // Fresh by the clock (e.g. polled twice within a period) but no new tick: no ping.
  WatchdogGate gate(kStale);
  EXPECT_TRUE(gate.should_ping(1.000, 100, 0.995));
  EXPECT_FALSE(gate.should_ping(1.001, 100, 0.995));
  EXPECT_TRUE(gate.should_ping(1.010, 101, 1.005));
}

TEST(WatchdogGate, AMovedHeartbeatWithAnOldTickGetsNoPing) {
  // The count moved since the last ping, but the loop stalled right after: the stall wins.
  WatchdogGate gate(kStale);
  EXPECT_TRUE(gate.should_ping(1.0, 100, 0.995));
  EXPECT_FALSE(gate.should_ping(1.5, 120, 1.2));
  // The refusal did not count as a ping: the next fresh tick pings.
  EXPECT_TRUE(gate.should_ping(2.0, 121, 1.995));
}

TEST(WatchdogGate, StalenessBoundIsInclusive) {
  WatchdogGate gate(0.25);  // exact in binary, so the boundary is exact too
  EXPECT_TRUE(gate.should_ping(1.25, 1, 1.0));
  EXPECT_FALSE(gate.should_ping(2.0, 2, 1.5));
}

TEST(WatchdogGate, ATickStampedAfterThePollReadTheClockIsFresh) {
  WatchdogGate gate(kStale);
  EXPECT_TRUE(gate.should_ping(1.0, 5, 1.002));
}

TEST(WatchdogGate, ANanTickTimeIsStale) {
  WatchdogGate gate(kStale);
  EXPECT_FALSE(gate.should_ping(1.0, 5, std::numeric_limits<double>::quiet_NaN()));
}

TEST(WatchdogGate, AWrappedCounterHasMoved) {
  WatchdogGate gate(kStale);
  EXPECT_TRUE(gate.should_ping(1.0, std::numeric_limits<std::uint64_t>::max(), 0.995));
  EXPECT_TRUE(gate.should_ping(1.5, 3, 1.495));
}

TEST(WatchdogGate, RejectsANonsenseStaleness) {
  EXPECT_THROW(WatchdogGate(0.0), std::invalid_argument);
  EXPECT_THROW(WatchdogGate(-0.03), std::invalid_argument);
  EXPECT_THROW(WatchdogGate(std::numeric_limits<double>::infinity()), std::invalid_argument);
  EXPECT_THROW(WatchdogGate(std::nan("")), std::invalid_argument);
}

}  // namespace
}  // namespace hoop::daemon
