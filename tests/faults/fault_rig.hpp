#pragma once
// One fault case's world: `hoopsim serve` (the world, writing its truth), two relays on
// loopback (udp_relay.hpp: NatNet to the daemon, CRTP over UDP to the vehicle) and hoopd on
// config/hoopsim.yaml pointed at the relays, driven by hoopctl. A case flies the vehicle to a
// state, injects its fault through a relay (or a signal, a limit, a socket load), and judges
// the failsafe from the daemon's log, the world's truth (world_truth.hpp) and the records.
// Each case prints one "[fault] ..." line with its measured figures (docs/failsafes.md's
// table is made from them: tools/dev faults).

#include <sys/resource.h>
#include <time.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>

#include "tests/faults/udp_relay.hpp"
#include "tests/faults/world_truth.hpp"
#include "tests/free_ports.hpp"
#include "tests/integration/process_rig.hpp"
#include "tests/tools/hoopsim_process.hpp"

namespace hoop::testing {

struct RigOptions {
  std::uint64_t seed = 1;
  std::string extra_config;            // YAML appended to the config (later keys win)
  std::function<void()> daemon_child;  // runs in hoopd's child before exec (limits)
};

class FaultRig {
 public:
  explicit FaultRig(const RigOptions& o = {}) : options_(o) {
    char dir[] = "/tmp/hoop-fault-XXXXXX";
    dir_ = mkdtemp(dir);
    const int base = free_udp_block(5);  // natnet, its relay, crtp, its relay, natnet data
    natnet_ = base;
    natnet_relay_ = base + 1;
    crtp_ = base + 2;
    crtp_relay_ = base + 3;
    config_ = dir_ + "/hoopd.yaml";
    write_config();
    world_ = std::make_unique<HoopsimProcess>(std::vector<std::string>{
        "serve", "--config", config_, "--natnet", "127.0.0.1:" + std::to_string(natnet_), "--crtp",
        "udp://127.0.0.1:" + std::to_string(crtp_), "--seed", std::to_string(o.seed), "--truth",
        truth_path()});
    mocap_ = std::make_unique<UdpRelay>(natnet_relay_, natnet_, o.seed);
    link_ = std::make_unique<UdpRelay>(crtp_relay_, crtp_, o.seed + 1);
  }
  ~FaultRig() {
    daemon_.reset();
    link_.reset();
    mocap_.reset();
    world_.reset();
    // HOOP_KEEP_TEST_FILES=1 keeps the case's files (config, truth) for a look afterwards.
    if (const char* keep = std::getenv("HOOP_KEEP_TEST_FILES"); keep && std::string(keep) == "1") {
      std::printf("[fault files] %s\n", dir_.c_str());
    } else {
      std::filesystem::remove_all(dir_);
    }
  }

  // Starts (or restarts) hoopd once the world listens.
  bool start() {
    if (!world_->wait_for("listening")) return false;
    started_ns_ = wall_ns();
    daemon_ = std::make_unique<Daemon>(config_, "", 0, options_.daemon_child);
    return daemon_->wait_up();
  }
  Daemon& daemon() { return *daemon_; }
  UdpRelay& mocap() { return *mocap_; }
  UdpRelay& link() { return *link_; }
  HoopsimProcess& world() { return *world_; }
  std::int64_t started_ns() const { return started_ns_; }

  // Arm and take off; true once the daemon says `state` (TakingOff, once airborne: z > 0.3 m).
  bool take_off(const std::string& until = "Hovering") {
    if (!wait_until([&] { return daemon_->ctl("arm").rc == 0; })) return false;
    if (daemon_->ctl("takeoff").rc != 0) return false;
    if (until == "TakingOff") {
      return wait_until([&] {
        const auto rows = read_truth(truth_path());
        return !rows.empty() && rows.back().z > 0.3;
      });
    }
    return daemon_->wait_state(until);
  }
  // From Hovering, a trial to `state` (WaitingForThrow, Tracking, Committed, GoalHover).
  bool trial_to(const std::string& state) {
    if (daemon_->ctl("trigger").rc != 0) return false;
    return daemon_->wait_state(state);
  }

  // The fault begins now: the world's time and the wall clock are noted.
  void mark() {
    mark_ns_ = wall_ns();
    const auto rows = read_truth(truth_path());
    mark_t_ = rows.empty() ? 0.0 : rows.back().t;
  }
  double mark_t() const { return mark_t_; }
  // The world time of a wall-clock instant after the mark.
  double world_time(std::int64_t wall_ns) const {
    return mark_t_ + static_cast<double>(wall_ns - mark_ns_) * 1e-9;
  }

  // The world's truth from the mark on.
  Verdict verdict() const { return judge(read_truth(truth_path()), mark_t_); }
  std::vector<TruthRow> truth() const { return read_truth(truth_path()); }
  // Waits until the vehicle is on the floor with its motors stopped, or `seconds` of world time
  // have passed since the mark.
  bool wait_settled(double seconds) const {
    return wait_until([&] {
      const auto rows = read_truth(truth_path());
      if (rows.empty()) return false;
      const TruthRow& r = rows.back();
      return (r.ground && r.thrust == 0 && r.t > mark_t_ + 0.5) || r.t > mark_t_ + seconds;
    });
  }
  // Waits for `seconds` of world time after the mark.
  void hold(double seconds) const {
    wait_until([&] {
      const auto rows = read_truth(truth_path());
      return !rows.empty() && rows.back().t > mark_t_ + seconds;
    });
  }

  // Milliseconds from the mark to the first daemon log line after it holding `text` (its
  // spdlog stamp, wall clock, ms); nullopt when there is none.
  std::optional<double> latency_ms(const std::string& text) const {
    std::istringstream in(daemon_->log());
    std::string line;
    while (std::getline(in, line)) {
      if (line.find(text) == std::string::npos) continue;
      const auto at = stamp_ns(line);
      if (at && *at >= mark_ns_ - 1'000'000) return static_cast<double>(*at - mark_ns_) / 1e6;
    }
    return std::nullopt;
  }

  // The daemon's log lines from the mark on.
  std::string log_since_mark() const {
    std::istringstream in(daemon_->log());
    std::string line, out;
    while (std::getline(in, line)) {
      const auto at = stamp_ns(line);
      if (at && *at >= mark_ns_ - 1'000'000) out += line + "\n";
    }
    return out;
  }

  // The flight log CSVs under the daemon's logs/ directory, and whether every row is whole
  // (as many fields as the header).
  struct Records {
    int files = 0;
    int rows = 0;
    bool whole = true;
    int trials = 0;  // lines of trials.jsonl
  };
  Records records() const {
    Records r;
    const std::filesystem::path logs = std::filesystem::path(daemon_->dir()) / "logs";
    if (!std::filesystem::exists(logs)) return r;
    for (const auto& e : std::filesystem::directory_iterator(logs)) {
      std::ifstream in(e.path());
      std::string line;
      if (e.path().extension() == ".jsonl") {
        while (std::getline(in, line)) r.trials += line.empty() ? 0 : 1;
        continue;
      }
      if (e.path().extension() != ".csv") continue;
      ++r.files;
      std::size_t fields = 0;
      bool header = true;
      std::string all((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
      if (!all.empty() && all.back() != '\n') r.whole = false;
      std::istringstream rows(all);
      while (std::getline(rows, line)) {
        const std::size_t n = std::count(line.begin(), line.end(), ',') + 1;
        if (header) {
          fields = n;
          header = false;
          continue;
        }
        ++r.rows;
        if (n != fields) r.whole = false;
      }
    }
    return r;
  }

  // One line for the fault table.
  void report(const std::string& name, const std::string& failsafe, std::optional<double> latency,
              const Verdict& v, const std::string& records) const {
    std::printf(
        "[fault] %s | %s | %s | %s | %s\n", name.c_str(), failsafe.c_str(),
        latency ? (std::to_string(static_cast<int>(std::lround(*latency))) + " ms").c_str() : "-",
        v.to_string().c_str(), records.c_str());
    std::fflush(stdout);
  }

  std::string truth_path() const { return dir_ + "/truth.csv"; }
  const std::string& dir() const { return dir_; }

  static std::int64_t wall_ns() {
    timespec ts{};
    clock_gettime(CLOCK_REALTIME, &ts);
    return static_cast<std::int64_t>(ts.tv_sec) * 1'000'000'000 + ts.tv_nsec;
  }

 private:
  // spdlog's "[YYYY-MM-DD HH:MM:SS.mmm]" (local time) as wall-clock ns.
  static std::optional<std::int64_t> stamp_ns(const std::string& line) {
    std::tm tm{};
    int ms = 0;
    if (std::sscanf(line.c_str(), "[%d-%d-%d %d:%d:%d.%d]", &tm.tm_year, &tm.tm_mon, &tm.tm_mday,
                    &tm.tm_hour, &tm.tm_min, &tm.tm_sec, &ms) != 7) {
      return std::nullopt;
    }
    tm.tm_year -= 1900;
    tm.tm_mon -= 1;
    tm.tm_isdst = -1;
    const std::time_t s = std::mktime(&tm);
    return static_cast<std::int64_t>(s) * 1'000'000'000 + static_cast<std::int64_t>(ms) * 1'000'000;
  }

  void write_config() {
    std::string text = read_file(HOOP_SOURCE_DIR "/config/hoopsim.yaml");
    auto replace_line = [&](const std::string& key, const std::string& value) {
      const auto at = text.find("\n  " + key + ":");
      if (at == std::string::npos) throw std::runtime_error("config/hoopsim.yaml has no " + key);
      const auto end = text.find('\n', at + 1);
      text = text.substr(0, at) + "\n  " + key + ": " + value + text.substr(end);
    };
    replace_line("mocap", "\"natnet://127.0.0.1:" + std::to_string(natnet_relay_ + 3) +
                              "?cmd=" + std::to_string(natnet_relay_) + "\"");
    replace_line("link", "\"udp://127.0.0.1:" + std::to_string(crtp_relay_) + "\"");
    std::ofstream(config_) << text << options_.extra_config;
  }

  RigOptions options_;
  std::string dir_, config_;
  int natnet_ = 0, natnet_relay_ = 0, crtp_ = 0, crtp_relay_ = 0;
  std::unique_ptr<HoopsimProcess> world_;
  std::unique_ptr<UdpRelay> mocap_, link_;
  std::unique_ptr<Daemon> daemon_;
  std::int64_t mark_ns_ = 0, started_ns_ = 0;
  double mark_t_ = 0.0;
};

}  // namespace hoop::testing
