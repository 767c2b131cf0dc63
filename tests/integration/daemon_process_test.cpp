// hoopd and hoopctl as real processes over a real control socket, through whole simulated
// trials in real time: the state sequence and the result, a kill, and clients that misbehave
// (killed mid-line, a flood of malformed requests, a peer that may not connect) while a trial
// is flown.

#include <fcntl.h>
#include <grp.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/socket.h>
#include <sys/un.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "daemon/control/protocol.hpp"
#include "daemon/flight_log_reader.hpp"
#include "io/wire/json.hpp"
#include "tests/integration/process_rig.hpp"
#include "tools/hoopsim/flight_replay.hpp"

namespace {

using namespace std::chrono_literals;
using hoop::testing::Daemon;
using hoop::testing::Output;
using hoop::testing::run;

int connect_to(const std::string& path) {
  const int fd = socket(AF_UNIX, SOCK_STREAM, 0);
  sockaddr_un a{};
  a.sun_family = AF_UNIX;
  path.copy(a.sun_path, sizeof a.sun_path - 1);
  if (connect(fd, reinterpret_cast<sockaddr*>(&a), sizeof a) != 0) {
    close(fd);
    return -1;
  }
  return fd;
}

// Arms, takes off, waits for the hover and triggers: the trial is then under way.
void start_trial(Daemon& d) {
  ASSERT_EQ(d.ctl("arm").rc, 0) << d.log();
  ASSERT_EQ(d.ctl("takeoff").rc, 0);
  const Output early = d.ctl("trigger");
  EXPECT_EQ(early.rc, 1) << "trigger is refused until hovering";
  EXPECT_NE(early.text.find("trigger is refused in TakingOff"), std::string::npos) << early.text;
  ASSERT_TRUE(d.wait_state("Hovering")) << d.log();
  ASSERT_EQ(d.ctl("trigger").rc, 0);
}

// The daemon's own score (from mocap) of a trial that crossed the hoop, and the simulated
// world's true score of it agree. (Whether it is clean depends, on a machine that is not a
// real-time host, on how the host scheduled the trial; hoopsim trials measures the controller.)
void expect_result(const Daemon& d) {
  const Output trial = d.ctl("--json trial");
  const auto reply = hoop::control_socket::parse_reply(trial.text.substr(0, trial.text.find('\n')));
  ASSERT_TRUE(reply) << trial.text;
  const hoop::io::Json& data = reply->reply.data;
  ASSERT_TRUE(data.contains("outcome") && data.contains("error_cm") && data.contains("sim_truth"))
      << trial.text;
  const hoop::io::Json& truth = data.at("sim_truth");
  EXPECT_TRUE(data.at("crossed").get<bool>()) << trial.text;
  EXPECT_TRUE(truth.at("crossed").get<bool>()) << trial.text;
  EXPECT_EQ(data.at("outcome").get<std::string>(), truth.at("outcome").get<std::string>())
      << trial.text;
  EXPECT_NEAR(data.at("error_cm").get<double>(), truth.at("error_cm").get<double>(), 2.0)
      << trial.text;
  EXPECT_LT(data.at("error_cm").get<double>(), 44.0) << "through the ring: " << trial.text;
  EXPECT_GT(data.at("replans").get<double>(), 3.0);
  std::printf("trial: %s\n", trial.text.c_str());
}

TEST(DaemonProcess, FliesAWholeTrialThroughHoopctl) {
  Daemon d;
  ASSERT_TRUE(d.wait_up()) << d.log();
  EXPECT_EQ(d.ctl("trial").rc, 1) << "no trial yet";
  start_trial(d);
  ASSERT_TRUE(d.wait_trial()) << d.log();
  expect_result(d);
  const Output human = d.ctl("trial");
  EXPECT_NE(human.text.find(" cm, crossed"), std::string::npos) << human.text;

  ASSERT_EQ(d.ctl("land").rc, 0);
  ASSERT_TRUE(d.wait_state("Disarmed")) << d.log();
  EXPECT_EQ(d.stop(), 0) << d.log();
  // The trial is recorded as the crossing is behind the quad (GoalHover), so the land comes
  // from there.
  const std::vector<std::string> expected{
      "Disarmed>Armed",           "Armed>TakingOff",          "TakingOff>Hovering",
      "Hovering>WaitingForThrow", "WaitingForThrow>Tracking", "Tracking>Committed",
      "Committed>GoalHover",      "GoalHover>Landing",        "Landing>Disarmed"};
  EXPECT_EQ(d.transitions(), expected) << d.log();
  EXPECT_NE(access(d.socket().c_str(), F_OK), 0) << "the socket file is removed at exit";

  // One flight log, from the arm to the disarm after landing, and the trial in trials.jsonl.
  std::vector<std::filesystem::path> logs;
  for (const auto& e : std::filesystem::directory_iterator(d.dir() + "/logs")) {
    if (e.path().extension() == ".csv") logs.push_back(e.path());
  }
  ASSERT_EQ(logs.size(), 1u);
  std::ifstream trials(d.dir() + "/logs/trials.jsonl");
  std::string trial_line;
  ASSERT_TRUE(std::getline(trials, trial_line)) << "the trial is in trials.jsonl";
  EXPECT_NE(trial_line.find("\"number\":1"), std::string::npos) << trial_line;
  EXPECT_NE(trial_line.find("\"sim_truth\""), std::string::npos) << trial_line;
  EXPECT_EQ(logs[0].filename().string().rfind("cf1-", 0), 0u) << logs[0];
  std::ifstream csv(logs[0]);
  std::string line, first, last;
  std::getline(csv, line);
  EXPECT_EQ(line.rfind("t,flight,state,quad_tracked,", 0), 0u) << line;
  int rows = 0, tracking = 0;
  while (std::getline(csv, line)) {
    if (rows++ == 0) first = line;
    if (line.find(",Tracking,") != std::string::npos) ++tracking;
    last = line;
  }
  EXPECT_GT(rows, 600) << "a row a tick, 100 a second, over a flight of more than 6 s";
  EXPECT_GT(tracking, 5);
  EXPECT_NE(first.find(",Armed,"), std::string::npos) << first;
  EXPECT_NE(last.find(",Disarmed,"), std::string::npos) << last;

  // The log plays back (hoopsim replay): the flight's states in order and the plans it flew.
  const auto log = hoop::daemon::FlightLog::read(logs[0]);
  ASSERT_TRUE(log) << log.error().message;
  const hoop::tools::FlightReplay played = hoop::tools::replay(*log, 9.81);
  std::vector<std::string> states;
  for (const auto& s : played.states) states.push_back(s.state);
  EXPECT_EQ(states, (std::vector<std::string>{"Armed", "TakingOff", "Hovering", "WaitingForThrow",
                                              "Tracking", "Committed", "GoalHover", "Landing",
                                              "Disarmed"}));
  EXPECT_GT(played.plans.size(), 3u);
  int compared = 0;
  for (const auto& p : played.plans) {
    if (!p.seen.allFinite()) continue;
    ++compared;
    EXPECT_LT(p.forecast_error(), 0.3) << "plan " << p.number;
  }
  EXPECT_GT(compared, 3) << "most plans' crossings fall inside the log, with the hoop's fit known";
  // And the same from the command line.
  const Output replayed = run(std::string(HOOPSIM) + " replay " + logs[0].string());
  EXPECT_EQ(replayed.rc, 0) << replayed.text;
  EXPECT_NE(replayed.text.find(hoop::tools::describe(played)), std::string::npos) << replayed.text;
  const Output missing = run(std::string(HOOPSIM) + " replay " + d.dir() + "/no-such.csv");
  EXPECT_EQ(missing.rc, 1);
  EXPECT_NE(missing.text.find("no-such.csv: cannot be read"), std::string::npos) << missing.text;
  std::printf("%s", replayed.text.c_str());
}

TEST(DaemonProcess, MisbehavingClientsDoNotDisturbATrial) {
  Daemon d;
  ASSERT_TRUE(d.wait_up()) << d.log();
  start_trial(d);

  // A client killed in the middle of a line: nothing runs.
  const pid_t half = fork();
  if (half == 0) {
    const int fd = connect_to(d.socket());
    const char partial[] = "{\"v\":1,\"cmd\":\"ki";
    (void)!write(fd, partial, sizeof partial - 1);
    raise(SIGKILL);
  }
  waitpid(half, nullptr, 0);

  // A flood of malformed requests, each answered with an error, the connection still usable.
  const int fd = connect_to(d.socket());
  ASSERT_GE(fd, 0);
  std::string flood;
  for (int i = 0; i < 300; ++i) flood += "{not json " + std::to_string(i) + "\n";
  flood += "{\"v\":1,\"id\":9,\"cmd\":\"status\"}\n";
  ASSERT_EQ(write(fd, flood.data(), flood.size()), static_cast<ssize_t>(flood.size()));
  std::string replies;
  char buf[65536];
  for (int i = 0; i < 200 && replies.find("\"id\":9") == std::string::npos; ++i) {
    const ssize_t n = read(fd, buf, sizeof buf);
    if (n <= 0) break;
    replies.append(buf, static_cast<std::size_t>(n));
  }
  close(fd);
  EXPECT_NE(replies.find("\"id\":9,\"ok\":true"), std::string::npos) << replies.substr(0, 400);
  EXPECT_GE(std::count(replies.begin(), replies.end(), '\n'), 301);

  // A peer that is neither root, nor the daemon's user, nor in its group.
  const pid_t stranger = fork();
  if (stranger == 0) {
    if (setgroups(0, nullptr) != 0 || setgid(65534) != 0 || setuid(65534) != 0) _exit(3);
    const Output o = run(std::string(HOOPCTL) + " --socket " + d.socket() + " kill");
    _exit(o.rc);
  }
  int status = 0;
  waitpid(stranger, &status, 0);
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 4) << "permission denied";

  ASSERT_TRUE(d.wait_trial()) << d.log();
  expect_result(d);
  const std::string after = d.state();
  EXPECT_TRUE(after == "GoalHover" || after == "Hovering")
      << after << ": neither the stranger's nor the half line's kill ran";

  // A kill goes through at once. (Its latency target, 20 ms, is measured, not asserted:
  // performance is for benchmarks; this checks that the stop went out because of the kill.)
  const Output k = d.ctl("kill");
  EXPECT_EQ(k.rc, 0) << k.text;
  ASSERT_TRUE(d.wait_state("Emergency"));
  const hoop::io::Json s = d.status();
  const hoop::io::Json* latency = hoop::io::find_member(s, "latency");
  ASSERT_TRUE(latency && latency->contains("kill_to_stop_ms"));
  const double kill_ms = latency->at("kill_to_stop_ms").get<double>();
  EXPECT_GE(kill_ms, 0.0) << "the stop went out after the kill";
  std::printf("kill -> stop on the link: %.3f ms\n", kill_ms);
  EXPECT_EQ(d.ctl("disarm").rc, 0);
  EXPECT_EQ(d.stop(), 0) << d.log();
}

TEST(DaemonProcess, SighupReloadsWhenDisarmedAndSigtermLandsFirst) {
  Daemon d;
  ASSERT_TRUE(d.wait_up()) << d.log();
  d.signal(SIGHUP);
  EXPECT_TRUE(d.wait_log("config reloaded")) << d.log();
  ASSERT_TRUE(d.wait_up()) << "a new session answers on the same socket";

  ASSERT_EQ(d.ctl("arm").rc, 0) << d.log();
  ASSERT_EQ(d.ctl("takeoff").rc, 0);
  ASSERT_TRUE(d.wait_state("Hovering")) << d.log();
  d.signal(SIGHUP);
  EXPECT_TRUE(d.wait_log("SIGHUP refused")) << d.log();
  EXPECT_NE(d.log().find("SIGHUP refused: the config is reloaded only when disarmed (now "
                         "Hovering)"),
            std::string::npos)
      << d.log();
  EXPECT_EQ(d.state(), "Hovering");

  d.signal(SIGTERM);
  EXPECT_TRUE(d.wait_log("SIGTERM while Hovering: landing before exit")) << d.log();
  d.signal(SIGINT);  // issue 13: a second one was ignored without a word
  EXPECT_TRUE(d.wait_log("SIGINT again: already landing before exit")) << d.log();
  EXPECT_EQ(d.stop(), 0) << d.log();  // lands, then exits
  const std::vector<std::string> t = d.transitions();
  ASSERT_GE(t.size(), 2u) << d.log();
  EXPECT_EQ(t[t.size() - 2], "Hovering>Landing") << d.log();
  EXPECT_EQ(t.back(), "Landing>Disarmed") << d.log();
  EXPECT_NE(d.log().find("SIGTERM while Hovering: landing before exit"), std::string::npos);
}

// The hardware config on a machine without the hardware: the link that cannot open says why.
TEST(DaemonProcess, SaysWhichTransportCannotOpen) {
  const Output o = run(std::string(HOOPD) + " --config " HOOP_SOURCE_DIR
                                            "/config/hoopd.yaml --socket /tmp/hoopd-no-such.sock");
  EXPECT_EQ(o.rc, 1) << o.text;
  EXPECT_NE(o.text.find("transports.link radio://0/80/2M/E7E7E7E7E7: "), std::string::npos)
      << o.text;
  EXPECT_NE(o.text.find("Crazyradio"), std::string::npos) << "the dongle is named: " << o.text;
}

// What a service manager sees: READY=1 once up, STATUS= with the state, and WATCHDOG=1 at a
// fraction of the watchdog interval while the control loop ticks.
TEST(DaemonProcess, TellsTheServiceManagerReadyStatusAndWatchdog) {
  char dir[] = "/tmp/hoopd-nfy-XXXXXX";
  ASSERT_NE(mkdtemp(dir), nullptr);
  const std::string path = std::string(dir) + "/notify";
  const int fd = socket(AF_UNIX, SOCK_DGRAM | SOCK_CLOEXEC, 0);
  sockaddr_un a{};
  a.sun_family = AF_UNIX;
  path.copy(a.sun_path, sizeof a.sun_path - 1);
  ASSERT_EQ(bind(fd, reinterpret_cast<sockaddr*>(&a), sizeof a), 0);
  const timeval wait{0, 100'000};
  setsockopt(fd, SOL_SOCKET, SO_RCVTIMEO, &wait, sizeof wait);

  Daemon d(HOOP_SOURCE_DIR "/tests/integration/sim_ci.yaml", path, 400'000);  // 0.4 s
  std::vector<std::string> messages;
  auto count = [&](const std::string& m) {
    return std::count_if(messages.begin(), messages.end(),
                         [&](const std::string& x) { return x.rfind(m, 0) == 0; });
  };
  // The pings' rate is the watchdog gate's, tested in virtual time (watchdog_gate_test.cpp);
  // here: they come, after one READY and a STATUS, for as long as the loop runs.
  const auto first = std::chrono::steady_clock::now();
  EXPECT_TRUE(hoop::testing::wait_until([&] {
    char buf[512];
    const ssize_t n = recv(fd, buf, sizeof buf, 0);
    if (n > 0) messages.emplace_back(buf, static_cast<std::size_t>(n));
    return count("WATCHDOG=1") >= 20;
  })) << d.log();
  const double took =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - first).count();
  close(fd);
  ASSERT_EQ(count("READY=1"), 1) << d.log();
  EXPECT_GE(count("STATUS=state Disarmed"), 1);
  std::printf("20 watchdog pings in %.2f s from the daemon's start (interval 0.4 s)\n", took);
  EXPECT_EQ(d.stop(), 0);
}

}  // namespace
