// FlightRuntime::command from two threads at once, as the daemon calls it: the control
// socket's thread for operators, the main thread for SIGTERM's landing. The control task
// runs on a thread of its own on the system's clock. Each caller must get the answer to its
// own command, never another's and never a timeout. Label `concurrency`: the tsan preset
// runs it under ThreadSanitizer, which also sees any unsynchronised access.

#include <gtest/gtest.h>

#include <atomic>
#include <thread>

#include "daemon/flight_runtime.hpp"
#include "tests/daemon/runtime_rig.hpp"
#include "tests/daemon/shipped_runtime.hpp"

namespace hoop::daemon {
namespace {

using namespace testing;

TEST(FlightRuntimeThreads, CommandsFromTwoThreadsAreEachAnsweredWithTheirOwnAnswer) {
  FakeLink link;
  link.alive = false;  // arming is refused (no mocap, no link); a landing on the ground too
  flight::FlightSoftware flight = hoop::testing::flight_software(settings());
  FlightRuntime runtime(flight, hoop::testing::shipped_limits(), link, nullptr);
  std::atomic<bool> stop{false};
  std::thread control([&] {
    const rt::TimeSource& time = rt::system_time();
    while (!stop.load()) {
      runtime.control_task().run(static_cast<double>(time.now_ns()) * 1e-9);
      time.sleep_until(time.now_ns() + 200'000);  // 0.2 ms
    }
  });
  constexpr int kEach = 300;
  std::atomic<int> wrong_a{0}, wrong_b{0};
  std::string first_wrong_a, first_wrong_b;
  auto caller = [&](Event e, std::string_view expect, std::atomic<int>& wrong, std::string& first) {
    for (int i = 0; i < kEach; ++i) {
      const CommandAck ack = runtime.command(e, 2.0);
      if (ack.ok || ack.reason.view().find(expect) == std::string_view::npos) {
        ++wrong;
        first = std::string(ack.reason.view());
        return;  // one is enough (and each lost answer costs the timeout)
      }
    }
  };
  std::thread a(caller, Event::kArm, "the quad is not tracked", std::ref(wrong_a),
                std::ref(first_wrong_a));
  std::thread b(caller, Event::kLand, "in flight, before Landing", std::ref(wrong_b),
                std::ref(first_wrong_b));
  a.join();
  b.join();
  stop = true;
  control.join();
  EXPECT_EQ(wrong_a.load(), 0) << "first: '" << first_wrong_a << "'";
  EXPECT_EQ(wrong_b.load(), 0) << "first: '" << first_wrong_b << "'";
}

}  // namespace
}  // namespace hoop::daemon
