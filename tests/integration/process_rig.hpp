#pragma once
// hoopd and hoopctl as real processes for the integration tests: run a command, start a
// daemon on a config with its own control socket in a scratch directory, drive it with hoopctl
// and read its log.

#include <fcntl.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "daemon/control/protocol.hpp"
#include "io/wire/json.hpp"
#include "tests/wait_until.hpp"

namespace hoop::testing {

using namespace std::chrono_literals;

struct Output {
  int rc = -1;
  std::string text;
};

inline Output run(const std::string& command) {
  Output out;
  FILE* p = popen((command + " 2>&1").c_str(), "r");
  if (!p) return out;
  char buf[4096];
  std::size_t n;
  while ((n = fread(buf, 1, sizeof buf, p)) > 0) out.text.append(buf, n);
  const int status = pclose(p);
  out.rc = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return out;
}

class Daemon {
 public:
  // `config`: the file hoopd flies; `notify`: a NOTIFY_SOCKET path for sd_notify, with a
  // watchdog of `watchdog_usec`; `in_child` runs in the child just before the exec (limits).
  explicit Daemon(const std::string& config = HOOP_SOURCE_DIR "/tests/integration/sim_ci.yaml",
                  const std::string& notify = "", int watchdog_usec = 0,
                  const std::function<void()>& in_child = {}) {
    char dir[] = "/tmp/hoopd-it-XXXXXX";
    dir_ = mkdtemp(dir);
    socket_ = dir_ + "/c.sock";
    log_ = dir_ + "/hoopd.log";
    pid_ = fork();
    if (pid_ == 0) {
      if (chdir(dir_.c_str()) != 0) _exit(126);  // flight logs go to ./logs
      if (!notify.empty()) {
        setenv("NOTIFY_SOCKET", notify.c_str(), 1);
        setenv("WATCHDOG_USEC", std::to_string(watchdog_usec).c_str(), 1);
        setenv("WATCHDOG_PID", std::to_string(getpid()).c_str(), 1);
      }
      const int fd = open(log_.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
      dup2(fd, 2);
      dup2(fd, 1);
      if (in_child) in_child();
      execl(HOOPD, HOOPD, "--config", config.c_str(), "--socket", socket_.c_str(),
            static_cast<char*>(nullptr));
      _exit(127);
    }
  }
  ~Daemon() {
    if (pid_ > 0) {
      kill(pid_, SIGKILL);
      waitpid(pid_, nullptr, 0);
    }
    // HOOP_KEEP_TEST_FILES=1 keeps the daemon's log and flight logs for a look afterwards.
    if (const char* keep = std::getenv("HOOP_KEEP_TEST_FILES"); keep && std::string(keep) == "1") {
      std::printf("[daemon files] %s\n", dir_.c_str());
    } else {
      std::filesystem::remove_all(dir_);
    }
  }
  // Waits (to a generous deadline, tests/wait_until.hpp) until the socket answers.
  bool wait_up() {
    return hoop::testing::wait_until([&] { return ctl("status").rc == 0; });
  }
  Output ctl(const std::string& args) const {
    return run(std::string(HOOPCTL) + " --socket " + socket_ + " " + args);
  }
  // The `data` of a status reply.
  hoop::io::Json status() const {
    const Output o = ctl("--json status");
    const auto reply = hoop::control_socket::parse_reply(o.text.substr(0, o.text.find('\n')));
    if (!reply) return {};
    return reply->reply.data;
  }
  std::string state() const {
    const hoop::io::Json s = status();
    const hoop::io::Json* st = hoop::io::find_member(s, "state");
    return st && st->is_string() ? st->get<std::string>() : "";
  }
  bool wait_state(const std::string& want) const {
    return hoop::testing::wait_until([&] { return state() == want; });
  }
  bool wait_trial() const {
    return hoop::testing::wait_until([&] { return ctl("trial").rc == 0; });
  }
  // Until the log holds `text`.
  bool wait_log(const std::string& text) const {
    return hoop::testing::wait_until([&] { return log().find(text) != std::string::npos; });
  }
  void signal(int sig) const { kill(pid_, sig); }
  pid_t pid() const { return pid_; }
  // SIGKILL, and the child reaped (a crash, as systemd would see it).
  void kill9() {
    if (pid_ <= 0) return;
    kill(pid_, SIGKILL);
    waitpid(pid_, nullptr, 0);
    pid_ = -1;
  }
  // The exit status once it has exited by itself (-2: still running at a generous deadline).
  int wait_exit() {
    int status = 0;
    if (!hoop::testing::wait_until([&] { return waitpid(pid_, &status, WNOHANG) == pid_; })) {
      return -2;
    }
    pid_ = -1;
    return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  }
  // SIGTERM, then the exit status.
  int stop() {
    kill(pid_, SIGTERM);
    return wait_exit();
  }
  std::string log() const {
    std::ifstream in(log_);
    std::stringstream ss;
    ss << in.rdbuf();
    return ss.str();
  }
  // The "state A -> B" lines of the log, as "A>B".
  std::vector<std::string> transitions() const {
    std::vector<std::string> out;
    std::istringstream in(log());
    std::string line;
    while (std::getline(in, line)) {
      const auto at = line.find("state ");
      const auto arrow = line.find(" -> ");
      if (at == std::string::npos || arrow == std::string::npos) continue;
      const std::string from = line.substr(at + 6, arrow - at - 6);
      const std::string rest = line.substr(arrow + 4);
      out.push_back(from + ">" + rest.substr(0, rest.find(' ')));
    }
    return out;
  }
  const std::string& socket() const { return socket_; }
  const std::string& dir() const { return dir_; }

 private:
  std::string dir_, socket_, log_;
  pid_t pid_ = -1;
};

}  // namespace hoop::testing
