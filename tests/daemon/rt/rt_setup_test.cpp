#include "daemon/rt/rt_setup.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <pthread.h>
#include <sched.h>

#include <algorithm>
#include <sstream>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include "tests/daemon/rt/unprivileged_child.hpp"

namespace hoop::daemon::rt {
namespace {

using ::testing::HasSubstr;

// The kernel's own answer, asked the same way as a task thread would.
bool kernel_allows_fifo(int priority) {
  int result = -1;
  std::thread t([&] {
    sched_param param{};
    param.sched_priority = priority;
    result = pthread_setschedparam(pthread_self(), SCHED_FIFO, &param);
  });
  t.join();
  return result == 0;
}

// A report as lines the parent can take apart: "fifo=F locked=L", then "W: ..." per warning,
// or "E: ..." for an error (its newlines turned into " | ").
std::string describe(const Result<RtReport>& result) {
  std::ostringstream out;
  if (!result) {
    std::string message = result.error().message;
    for (std::size_t at; (at = message.find('\n')) != std::string::npos;) {
      message.replace(at, 1, " | ");
    }
    out << "E: " << message << "\n";
    return out.str();
  }
  out << "fifo=" << result->fifo_permitted << " locked=" << result->memory_locked << "\n";
  for (const std::string& w : result->warnings) out << "W: " << w << "\n";
  return out.str();
}

std::vector<std::string> lines_starting(const std::string& text, const std::string& prefix) {
  std::vector<std::string> found;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) {
    if (line.rfind(prefix, 0) == 0) found.push_back(line);
  }
  return found;
}

TEST(PrepareRealtime, WithoutRightsWarnsOncePerRightNamingLimitAndFix) {
  const auto child = testing::run_unprivileged(0, 64 * 1024, [](std::string& out) {
    out += describe(prepare_realtime({.lock_memory = true, .max_priority = 80}));
    out += describe(
        prepare_realtime({.lock_memory = true, .require_realtime = true, .max_priority = 80}));
    return 0;
  });
  ASSERT_EQ(child.exit_code, 0) << child.output;
  EXPECT_THAT(child.output, HasSubstr("fifo=0 locked=0\n"));
  const auto warnings = lines_starting(child.output, "W: ");
  ASSERT_EQ(warnings.size(), 2u) << child.output;
  EXPECT_THAT(warnings[0], HasSubstr("no SCHED_FIFO"));
  EXPECT_THAT(warnings[0], HasSubstr("RLIMIT_RTPRIO is 0 and CAP_SYS_NICE is not held"));
  EXPECT_THAT(warnings[0], HasSubstr("SCHED_OTHER"));
  EXPECT_THAT(warnings[0], HasSubstr("LimitRTPRIO=80"));
  EXPECT_THAT(warnings[0], HasSubstr("/etc/security/limits.d"));
  EXPECT_THAT(warnings[1], HasSubstr("memory not locked"));
  EXPECT_THAT(warnings[1], HasSubstr("RLIMIT_MEMLOCK is 64 KiB and CAP_IPC_LOCK is not held"));
  EXPECT_THAT(warnings[1], HasSubstr("LimitMEMLOCK=infinity"));

  const auto errors = lines_starting(child.output, "E: ");
  ASSERT_EQ(errors.size(), 1u) << child.output;
  EXPECT_THAT(errors[0], HasSubstr("RLIMIT_RTPRIO is 0"));
  EXPECT_THAT(errors[0], HasSubstr("RLIMIT_MEMLOCK is 64 KiB"));
}

TEST(PrepareRealtime, WithoutMemoryLockingOnlyFifoIsAskedFor) {
  const auto child = testing::run_unprivileged(0, 64 * 1024, [](std::string& out) {
    out += describe(prepare_realtime({.lock_memory = false, .max_priority = 80}));
    out += describe(
        prepare_realtime({.lock_memory = false, .require_realtime = true, .max_priority = 80}));
    return 0;
  });
  ASSERT_EQ(child.exit_code, 0) << child.output;
  const auto warnings = lines_starting(child.output, "W: ");
  ASSERT_EQ(warnings.size(), 1u) << child.output;
  EXPECT_THAT(warnings[0], HasSubstr("no SCHED_FIFO"));
  const auto errors = lines_starting(child.output, "E: ");
  ASSERT_EQ(errors.size(), 1u) << child.output;
  EXPECT_THAT(errors[0], HasSubstr("RLIMIT_RTPRIO"));
  EXPECT_THAT(errors[0], ::testing::Not(HasSubstr("RLIMIT_MEMLOCK")));
}

// Up to RLIMIT_RTPRIO, the limit alone may grant SCHED_FIFO without any capability, and the
// verdict is the kernel's either way; one above it, the warning quotes the limit.
TEST(PrepareRealtime, TheVerdictIsTheKernelsAndAWarningQuotesTheLimit) {
  const int limit = static_cast<int>(
      std::min<rlim_t>(80, testing::hard_limit(RLIMIT_RTPRIO)));  // what the child can keep
  const int within = std::max(limit, 1);
  const auto child = testing::run_unprivileged(limit, 64 * 1024, [&](std::string& out) {
    out += describe(prepare_realtime({.lock_memory = false, .max_priority = within}));
    out += std::string("kernel=") + (kernel_allows_fifo(within) ? "1" : "0") + "\n";
    out += describe(prepare_realtime({.lock_memory = false, .max_priority = limit + 1}));
    return 0;
  });
  ASSERT_EQ(child.exit_code, 0) << child.output;
  const bool kernel = child.output.find("kernel=1") != std::string::npos;
  EXPECT_THAT(child.output,
              HasSubstr(kernel ? "fifo=1 locked=0\nkernel=1" : "fifo=0 locked=0\nW: "));
  EXPECT_THAT(child.output, HasSubstr("W: no SCHED_FIFO at priority " + std::to_string(limit + 1) +
                                      ": RLIMIT_RTPRIO is " + std::to_string(limit)));
}

TEST(PrepareRealtime, InThisProcessItsVerdictAgreesWithTheKernel) {
  const auto report = prepare_realtime({.lock_memory = false, .max_priority = 80});
  ASSERT_TRUE(report.ok()) << report.error().message;
  EXPECT_EQ(report->fifo_permitted, kernel_allows_fifo(80));
  EXPECT_EQ(report->warnings.size(), report->fifo_permitted ? 0u : 1u);
  EXPECT_FALSE(report->memory_locked);  // not asked for
}

TEST(PrepareRealtime, RejectsAPriorityOutsideFifosRange) {
  EXPECT_THROW((void)prepare_realtime({.lock_memory = false, .max_priority = 0}),
               std::invalid_argument);
  EXPECT_THROW((void)prepare_realtime({.lock_memory = false, .max_priority = 100}),
               std::invalid_argument);
}

}  // namespace
}  // namespace hoop::daemon::rt
