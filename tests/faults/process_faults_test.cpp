// Faults of the ground station itself (fault_rig.hpp): signals in every state, a full disk
// (the file-size limit: writes fail with EFBIG as they would with ENOSPC), the control socket
// abused through a live trial, and hoopd killed (-9) in hover and restarted 0.1 s later as its
// unit restarts it (systemd/hoopd.service: RestartSec=100ms).

#include <gtest/gtest.h>
#include <signal.h>
#include <sys/resource.h>
#include <sys/socket.h>
#include <sys/un.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <thread>

#include "tests/faults/fault_cases.hpp"

namespace {

using namespace hoop::testing;
using namespace std::chrono_literals;

struct SignalCase {
  const char* state;
  int signal;
  bool twice;
};

std::string name(const SignalCase& c) {
  return std::string(c.signal == SIGTERM  ? "SIGTERM"
                     : c.signal == SIGINT ? "SIGINT"
                                          : "SIGHUP") +
         (c.twice ? "Twice" : "") + "_" + c.state;
}

class SignalIn : public ::testing::TestWithParam<SignalCase> {};

// SIGTERM and SIGINT: on the ground hoopd exits at once; in flight it lands first, then exits
// 0 (a second signal is said, and changes nothing). SIGHUP in flight is refused and said.
TEST_P(SignalIn, LeavesTheVehicleSafe) {
  const SignalCase c = GetParam();
  FaultRig rig;
  const std::string state = c.state;
  if (state == "Disarmed") {
    ASSERT_TRUE(rig.start());
  } else if (state == "Armed") {
    ASSERT_TRUE(rig.start());
    ASSERT_TRUE(wait_until([&] { return rig.daemon().ctl("arm").rc == 0; }));
  } else {
    ASSERT_TRUE(reach(rig, state)) << rig.daemon().log();
  }
  rig.mark();
  rig.daemon().signal(c.signal);
  if (c.twice) {
    std::this_thread::sleep_for(200ms);  // the scenario's second press, not a synchronisation
    rig.daemon().signal(c.signal);
  }
  std::string failsafe;
  Verdict v;
  if (c.signal == SIGHUP) {
    EXPECT_TRUE(rig.daemon().wait_log("SIGHUP refused")) << rig.log_since_mark();
    rig.hold(1.0);
    EXPECT_EQ(rig.daemon().state(), state);
    failsafe = "refused in flight, said";
    v = land_after(rig);
    EXPECT_EQ(rig.daemon().stop(), 0);
  } else {
    const bool flying = state != "Disarmed" && state != "Armed";
    EXPECT_EQ(rig.daemon().wait_exit(), 0) << rig.daemon().log();
    if (flying && state != "Landing") {
      EXPECT_NE(rig.log_since_mark().find("landing before exit"), std::string::npos)
          << rig.log_since_mark();
    }
    if (c.twice) {
      EXPECT_NE(rig.log_since_mark().find("again"), std::string::npos);
    }
    failsafe = flying ? "lands, then exits 0" : "exits 0 at once";
    rig.wait_settled(30.0);
    v = rig.verdict();
  }
  EXPECT_TRUE(v.outcome == "landed" || v.outcome == "on floor") << v.to_string();
  const auto records = rig.records();
  EXPECT_TRUE(records.whole);
  rig.report("signal " + name(c), failsafe, std::nullopt, v, records_text(records));
}

INSTANTIATE_TEST_SUITE_P(
    Faults, SignalIn,
    ::testing::Values(SignalCase{"Disarmed", SIGTERM, false}, SignalCase{"Armed", SIGINT, false},
                      SignalCase{"TakingOff", SIGTERM, false},
                      SignalCase{"Hovering", SIGTERM, false}, SignalCase{"Tracking", SIGINT, false},
                      SignalCase{"Landing", SIGINT, true}, SignalCase{"Hovering", SIGHUP, false}),
    [](const ::testing::TestParamInfo<SignalCase>& i) { return name(i.param); });

// The flight log's file system refuses writes a few seconds into the flight: the flight goes
// on, the file keeps whole rows only, and the loss is counted and said.
TEST(Faults, AFullDiskCostsRowsThatAreCountedNotTheFlight) {
  RigOptions o;
  o.daemon_child = [] {
    signal(SIGXFSZ, SIG_IGN);  // write() then fails with EFBIG, as a full disk fails with ENOSPC
    const rlimit limit{48 * 1024, 48 * 1024};
    setrlimit(RLIMIT_FSIZE, &limit);
  };
  FaultRig rig(o);
  ASSERT_TRUE(reach(rig, "Hovering")) << rig.daemon().log();
  rig.mark();
  ASSERT_EQ(rig.daemon().ctl("trigger").rc, 0);
  ASSERT_TRUE(rig.daemon().wait_trial()) << rig.daemon().log();
  const Verdict v = land_after(rig);
  EXPECT_EQ(v.outcome, "landed") << v.to_string();
  EXPECT_TRUE(rig.daemon().wait_log("flight log: writing")) << rig.daemon().log();
  const hoop::io::Json status = rig.daemon().status();
  const auto* log = hoop::io::find_member(status, "log");
  ASSERT_TRUE(log) << "status has the flight log's counts";
  const auto* lost = hoop::io::find_member(*log, "rows_lost");
  ASSERT_TRUE(lost && lost->is_number());
  EXPECT_GT(lost->get<double>(), 0.0);
  const auto records = rig.records();
  EXPECT_TRUE(records.whole) << "cut back to whole rows";
  rig.report("full disk (file-size limit 48 KiB)",
             "flight goes on; " + std::to_string(static_cast<long>(lost->get<double>())) +
                 " rows lost, counted and said",
             std::nullopt, v, records_text(records));
}

// A client on the control socket that connects and never writes, one that writes a byte at a
// time, and one that floods status requests.
class SocketAbuse {
 public:
  explicit SocketAbuse(const std::string& path) {
    for (int i = 0; i < 12; ++i) idle_.push_back(open(path));
    threads_.emplace_back([this, path] {
      const int fd = open(path);
      const std::string line = "{\"id\":1,\"cmd\":\"status\"}\n";
      char buf[65536];
      while (!stop_.load()) {
        (void)::send(fd, line.data(), line.size(), MSG_NOSIGNAL);
        (void)recv(fd, buf, sizeof buf, MSG_DONTWAIT);
        ++flooded_;
      }
      ::close(fd);
    });
    threads_.emplace_back([this, path] {
      std::vector<int> slow;
      for (int i = 0; i < 4; ++i) slow.push_back(open(path));
      while (!stop_.load()) {
        for (int fd : slow) (void)::send(fd, "{", 1, MSG_NOSIGNAL);
        std::this_thread::sleep_for(100ms);  // the abuse's own pace
      }
      for (int fd : slow) ::close(fd);
    });
  }
  ~SocketAbuse() {
    stop_.store(true);
    for (auto& t : threads_) t.join();
    for (int fd : idle_) ::close(fd);
  }
  long flooded() const { return flooded_.load(); }

 private:
  static int open(const std::string& path) {
    const int fd = socket(AF_UNIX, SOCK_STREAM | SOCK_CLOEXEC, 0);
    sockaddr_un a{};
    a.sun_family = AF_UNIX;
    std::snprintf(a.sun_path, sizeof a.sun_path, "%s", path.c_str());
    (void)connect(fd, reinterpret_cast<const sockaddr*>(&a), sizeof a);
    return fd;
  }
  std::vector<int> idle_;
  std::vector<std::thread> threads_;
  std::atomic<bool> stop_{false};
  std::atomic<long> flooded_{0};
};

double round_trip_ms(FaultRig& rig, const std::string& command, int* rc) {
  const auto t0 = std::chrono::steady_clock::now();
  *rc = rig.daemon().ctl(command).rc;
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
}

// Through a live trial under that load (from the trigger on): the trial is flown, and land
// and kill get through (the emergency slots: docs/operating.md); other commands, status
// included, may be refused while the ordinary slots are taken, so the test follows the trial
// in the daemon's records. Round trips include hoopctl's own start-up.
TEST(Faults, ControlSocketAbuseDuringATrialDoesNotStopLandOrKill) {
  FaultRig rig;
  ASSERT_TRUE(reach(rig, "Hovering")) << rig.daemon().log();
  rig.mark();
  ASSERT_EQ(rig.daemon().ctl("trigger").rc, 0);
  std::vector<double> kills;
  double land_ms = 0.0;
  long flooded = 0;
  {
    SocketAbuse abuse(rig.daemon().socket());
    ASSERT_TRUE(wait_until([&] { return rig.records().trials == 1; })) << rig.daemon().log();
    ASSERT_TRUE(rig.daemon().wait_log("GoalHover -> Hovering")) << rig.daemon().log();
    int rc = -1;
    land_ms = round_trip_ms(rig, "land", &rc);
    EXPECT_EQ(rc, 0) << "land under load";
    rig.wait_settled(30.0);
    for (int i = 0; i < 5; ++i) {
      kills.push_back(round_trip_ms(rig, "kill", &rc));
      EXPECT_EQ(rc, 0) << "kill under load";
    }
    flooded = abuse.flooded();
  }
  std::sort(kills.begin(), kills.end());
  // The same round trip once the abuse has gone, in this run, for the ratio.
  std::vector<double> quiet;
  for (int i = 0; i < 5; ++i) {
    int rc = -1;
    quiet.push_back(round_trip_ms(rig, "kill", &rc));
    EXPECT_EQ(rc, 0);
  }
  std::sort(quiet.begin(), quiet.end());
  const Verdict v = rig.verdict();
  EXPECT_EQ(v.outcome, "landed") << v.to_string();
  EXPECT_EQ(rig.daemon().ctl("disarm").rc, 0) << "the operator disarms after the kills";
  const auto records = rig.records();
  EXPECT_TRUE(records.whole);
  EXPECT_EQ(records.trials, 1);
  char text[260];
  std::snprintf(text, sizeof text,
                "trial flown; land %.0f ms, kill median %.0f ms (max %.0f) round trip beside 17 "
                "abusive clients (%ld status requests), %.0f ms without them",
                land_ms, kills[2], kills[4], flooded, quiet[2]);
  rig.report("control socket abuse in a trial", text, std::nullopt, v, records_text(records));
}

// kill -9 in hover, restarted 0.1 s later: the new hoopd finds the vehicle airborne (mocap
// fresh, link alive), takes it over and lands it. The firmware held its last setpoint (it
// levels out only after 0.5 s without one), so the height lost is small.
TEST(Faults, AHoopdKilledInHoverIsRestartedAndLandsTheVehicle) {
  FaultRig rig;
  ASSERT_TRUE(reach(rig, "Hovering")) << rig.daemon().log();
  // The first legacy setpoint (CRTP port 3, channel 0) after the restart, as the link saw it:
  // when, and its thrust (bytes 13-14, little-endian).
  struct First {
    std::atomic<std::int64_t> at{0};
    std::atomic<unsigned> thrust{0};
  };
  auto first = std::make_shared<First>();
  const Faults watch = rewritten([first](std::vector<std::uint8_t>& bytes) {
    if (bytes.size() >= 15 && (bytes[0] >> 4) == 3 && (bytes[0] & 0x03) == 0 &&
        first->at.load() == 0) {
      first->thrust.store(bytes[13] | (bytes[14] << 8));
      first->at.store(FaultRig::wall_ns());
    }
    return true;
  });
  rig.mark();
  rig.daemon().kill9();
  std::this_thread::sleep_for(100ms);  // systemd's RestartSec, not a synchronisation
  rig.link().set(UdpRelay::kUp, watch);
  const std::int64_t exec_ns = FaultRig::wall_ns();
  ASSERT_TRUE(rig.start()) << "restarted";
  ASSERT_TRUE(wait_until([&] { return first->at.load() != 0; }));
  const double to_setpoint_ms = static_cast<double>(first->at.load() - exec_ns) / 1e6;
  EXPECT_GT(first->thrust.load(), 20000u) << "the take-over's first setpoint flies: no zero";
  EXPECT_TRUE(rig.daemon().wait_log("-> Landing")) << rig.daemon().log();
  rig.wait_settled(30.0);
  const Verdict v = rig.verdict();
  // Height lost while nothing flew the vehicle: from the kill to the new hoopd's first
  // setpoint (then its landing goes down at 0.4 m/s on purpose).
  const double taken_over = rig.world_time(first->at.load());
  double at_kill = NAN, lowest = INFINITY;
  for (const TruthRow& r : rig.truth()) {
    if (r.t < rig.mark_t() || r.t > taken_over + 0.05) continue;
    if (std::isnan(at_kill)) at_kill = r.z;
    lowest = std::min(lowest, r.z);
  }
  const double lost_cm = (at_kill - lowest) * 100.0;
  EXPECT_EQ(v.outcome, "landed") << v.to_string() << "\n" << rig.daemon().log();
  EXPECT_LT(lost_cm, 5.0);
  EXPECT_LT(to_setpoint_ms, 400.0) << "inside the firmware's 500 ms level-out, with the 0.1 s";
  const auto records = rig.records();
  char text[160];
  std::snprintf(text, sizeof text,
                "taken over and landed; exec to first setpoint %.0f ms, height lost %.1f cm",
                to_setpoint_ms, lost_cm);
  rig.report("hoopd kill -9 in hover, restart after 0.1 s", text, std::nullopt, v,
             records_text(records));
}

}  // namespace
