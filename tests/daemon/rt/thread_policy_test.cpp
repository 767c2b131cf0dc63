#include "daemon/rt/thread_policy.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <pthread.h>
#include <sched.h>

#include <atomic>
#include <string>

#include "tests/daemon/rt/unprivileged_child.hpp"

namespace hoop::daemon::rt {
namespace {

using ::testing::HasSubstr;

struct Seen {
  char name[16] = {};
  int policy = -1;
  int priority = -1;
};

Seen look_at_self() {
  Seen s;
  pthread_getname_np(pthread_self(), s.name, sizeof s.name);
  sched_param param{};
  pthread_getschedparam(pthread_self(), &s.policy, &param);
  s.priority = param.sched_priority;
  return s;
}

TEST(StartThread, NamesTheThreadCutTo15CharactersAndRunsTheBody) {
  Seen seen;
  auto started = start_thread("mocap_ingest_natnet", {}, false, [&seen] { seen = look_at_self(); });
  ASSERT_TRUE(started.ok()) << started.error().message;
  started.value().thread.join();
  EXPECT_STREQ(seen.name, "mocap_ingest_na");
  EXPECT_EQ(seen.policy, SCHED_OTHER);
  EXPECT_TRUE(started->warning.empty());
}

TEST(StartThread, WithoutPermissionAFifoPriorityMeansSchedOther) {
  Seen seen;
  auto started = start_thread("ctl", {.priority = 70}, false, [&seen] { seen = look_at_self(); });
  ASSERT_TRUE(started.ok()) << started.error().message;
  started.value().thread.join();
  EXPECT_EQ(seen.policy, SCHED_OTHER);
  EXPECT_EQ(seen.priority, 0);
}

TEST(StartThread, AnInvalidCpuOrPriorityIsAnErrorAndTheBodyNeverRuns) {
  std::atomic<int> ran{0};
  for (const ThreadPolicy policy : {ThreadPolicy{.cpu = 4096}, ThreadPolicy{.cpu = -2},
                                    ThreadPolicy{.priority = 120}, ThreadPolicy{.priority = -1}}) {
    auto started = start_thread("bad", policy, true, [&ran] { ++ran; });
    ASSERT_FALSE(started.ok());
    const std::string& message = started.error().message;
    EXPECT_THAT(message, HasSubstr("thread bad"));
    if (policy.cpu != -1) {
      EXPECT_THAT(message, HasSubstr("CPU " + std::to_string(policy.cpu)));
    } else {
      EXPECT_THAT(message, HasSubstr("priority " + std::to_string(policy.priority)));
    }
  }
  EXPECT_EQ(ran.load(), 0);
}

// Permitted by prepare_realtime, refused by the kernel for this one priority (above
// RLIMIT_RTPRIO): reported, and the thread still runs, under SCHED_OTHER.
TEST(StartThread, AFifoPriorityTheKernelRefusesIsAWarningNotAFailure) {
  // RLIMIT_RTPRIO is at most 10 in the child.
  const auto child = testing::run_unprivileged(10, 64 * 1024, [](std::string& out) {
    Seen seen;
    auto started = start_thread("ctl", {.priority = 50}, true, [&seen] { seen = look_at_self(); });
    if (!started) {
      out = "error: " + started.error().message;
      return 1;
    }
    started.value().thread.join();
    out = "policy=" + std::to_string(seen.policy) + " warning=" + started->warning;
    return 0;
  });
  ASSERT_EQ(child.exit_code, 0) << child.output;
  EXPECT_THAT(child.output, HasSubstr("policy=" + std::to_string(SCHED_OTHER) + " "));
  EXPECT_THAT(child.output, HasSubstr("warning=thread ctl: SCHED_FIFO priority 50 refused"));
}

}  // namespace
}  // namespace hoop::daemon::rt
