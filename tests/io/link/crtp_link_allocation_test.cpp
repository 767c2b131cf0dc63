// The CRTP link on the radio thread's path allocates nothing after construction: send,
// send_stop, service (connect sequence, reconnect, downlink decoding, the emulated vehicle
// behind the pipe), status, stats and notify_trigger, on both kinds of pipe.

#include <gtest/gtest.h>

#include "io/link/crtp_link.hpp"
#include "tests/counting_allocator.hpp"
#include "tests/io/link/emulated_pipe.hpp"

namespace hoop::io {
namespace {

using testing::EmulatedPipe;

void run(CrtpLink& link, EmulatedPipe& pipe, long& ms, long until_ms, bool stream) {
  for (; ms < until_ms; ++ms) {
    const double t = static_cast<double>(ms) * 1e-3;
    pipe.now = t;
    if (stream && ms % 10 == 0) link.send(t, {1.0f, -2.0f, 0.0f, 30000});
    link.service(t);
    if (ms % 10 == 0) {
      const LinkStatus s = link.status(t);
      const CrtpLinkStats st = link.stats();
      EXPECT_GE(st.packets_up, s.sent);
    }
  }
}

void no_allocation_after_construction(bool acknowledging) {
  CrazyflieEmulator cf;
  ASSERT_TRUE(cf.params().add("hoopsim", "throw", wire::ParamType::kUint8, 0));
  EmulatedPipe pipe(cf, {.acknowledges = acknowledging, .uplink_loss = 0.1, .downlink_loss = 0.1});
  CrtpLinkOptions o = testing::test_link_options();
  ASSERT_TRUE(
      o.add_param(*CrtpParamSetting::make("stabilizer.estimator", wire::ParamType::kUint8, 2)));
  o.trigger_param = *CrtpParamSetting::make("hoopsim.throw", wire::ParamType::kUint8, 1);
  CrtpLink link(pipe, o);
  long ms = 0;

  const std::size_t before = hoop::testing::thread_allocation_count();
  run(link, pipe, ms, 1500, false);  // the connect sequence
  run(link, pipe, ms, 2500, true);   // flying
  link.notify_trigger(2.5);
  run(link, pipe, ms, 3000, true);
  pipe.silent = true;  // an outage long enough to look like a reboot
  run(link, pipe, ms, 4500, true);
  pipe.silent = false;
  run(link, pipe, ms, 5500, true);
  link.send_stop(5.5);
  run(link, pipe, ms, 6000, false);
  const std::size_t allocations = hoop::testing::thread_allocation_count() - before;

  EXPECT_EQ(allocations, 0u);
  EXPECT_EQ(link.phase(), CrtpConnectPhase::kReady) << link.diagnostic();
  EXPECT_TRUE(cf.emergency_stopped());
  EXPECT_EQ(cf.param("hoopsim", "throw"), 1.0);
}

TEST(CrtpLinkAllocation, NoneOnAnAcknowledgingPipe) {
  no_allocation_after_construction(true);
}
TEST(CrtpLinkAllocation, NoneOnAPipeWithoutAcks) {
  no_allocation_after_construction(false);
}

}  // namespace
}  // namespace hoop::io
