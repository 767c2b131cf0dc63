// How quickly the control server's loop notices a stop it was not woken for (its poll waits at
// most 100 ms), and how long a status round trip takes on this machine. Reported, not asserted
// (tests/timing/report.hpp); the server's logic is tested in virtual time in
// tests/daemon/control/.

#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <thread>

#include "daemon/control/control_server.hpp"
#include "daemon/rt/histogram.hpp"
#include "daemon/rt/task_stats.hpp"
#include "tests/daemon/control/fake_handler.hpp"
#include "tests/daemon/control/test_support.hpp"
#include "tests/timing/report.hpp"
#include "tests/wait_until.hpp"

namespace hoop::control_socket::testing {
namespace {

using Clock = std::chrono::steady_clock;
using hoop::testing::report_timing;

std::int64_t ns_since(Clock::time_point t) {
  return std::chrono::duration_cast<std::chrono::nanoseconds>(Clock::now() - t).count();
}

TEST(ControlServerTiming, StopWithoutAWakeUpAndAStatusRoundTrip) {
  TempDir dir;
  FakeHandler handler;
  LogCapture log;
  auto server = ControlServer::open(options_in(dir), handler, log.logger());
  ASSERT_TRUE(server.ok()) << server.error().message;
  std::atomic<bool> stop{false}, returned{false};
  std::thread thread([&] {
    server.value()->run(stop);
    returned = true;
  });
  daemon::rt::Histogram round_trip;
  {
    TestClient client(dir.file("c.sock"));
    for (int i = 0; i < 200; ++i) {
      const auto sent = Clock::now();
      ASSERT_TRUE(client.call(R"({"v":1,"cmd":"status"})"));
      round_trip.record(ns_since(sent));
    }
  }
  const daemon::rt::DurationSummary rt = daemon::rt::summarize(round_trip);
  report_timing("control.status_round_trip.p50", rt.p50_us, "us");
  report_timing("control.status_round_trip.p99", rt.p99_us, "us");

  const auto asked = Clock::now();
  stop = true;  // no wake()
  EXPECT_TRUE(hoop::testing::wait_until([&] { return returned.load(); }));
  report_timing("control.stop_noticed_without_wake", static_cast<double>(ns_since(asked)) * 1e-6,
                "ms");
  if (!returned) server.value()->wake();
  thread.join();
}

}  // namespace
}  // namespace hoop::control_socket::testing
