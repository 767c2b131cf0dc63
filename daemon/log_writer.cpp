#include "daemon/log_writer.hpp"

#include <fcntl.h>
#include <spdlog/spdlog.h>
#include <time.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>

#include "daemon/flight_log_columns.hpp"
#include "io/monotonic_clock.hpp"

namespace hoop::daemon {

namespace {

constexpr double kFlushEvery = 1.0;  // s: at most this much of a flight is lost to a crash
// "20261217T021502.123Z": UTC to the millisecond.
std::string utc_stamp() {
  timespec now{};
  clock_gettime(CLOCK_REALTIME, &now);
  std::tm utc{};
  gmtime_r(&now.tv_sec, &utc);
  char stamp[32];
  std::strftime(stamp, sizeof stamp, "%Y%m%dT%H%M%S", &utc);
  return fmt::format("{}.{:03}Z", stamp, now.tv_nsec / 1'000'000);
}

bool flying(trial::State s) {
  return s != trial::State::kDisarmed;
}

}  // namespace

LogWriter::LogWriter(FlightRuntime& runtime, std::string directory, std::string vehicle,
                     std::function<io::Json(const TrialRecord&)> trial_json, WriteCall write)
    : runtime_(runtime),
      directory_(std::move(directory)),
      vehicle_(std::move(vehicle)),
      trial_json_(std::move(trial_json)),
      write_(std::move(write)),
      last_trial_(runtime.snapshot().last_trial.number) {
  status_.directory = directory_;
}

void LogWriter::run(const std::atomic<bool>& stop) {
  for (;;) {
    const bool last = stop.load(std::memory_order_acquire);
    drain(static_cast<double>(io::monotonic_ns()) * 1e-9);
    if (last) break;
    const timespec nap{0, 20'000'000};
    nanosleep(&nap, nullptr);
  }
  close_file();
  const std::uint64_t dropped = runtime_.telemetry_dropped();
  if (dropped > reported_drops_) {
    spdlog::warn("flight log: {} rows dropped in all (the writer fell behind)", dropped);
  }
}

void LogWriter::drain(double now_s) {
  TelemetryRow row;
  while (runtime_.take_telemetry(row)) write(row);
  const TrialRecord& trial = runtime_.snapshot().last_trial;
  if (trial.number != last_trial_) {
    last_trial_ = trial.number;
    write_trial(trial);
  }
  if (file_ && file_->dirty() && now_s - last_flush_s_ >= kFlushEvery) {
    const FlightLogCounts before = file_->counts();
    file_->flush();
    report(file_->path(), before);
    last_flush_s_ = now_s;
  }
  publish();
}

void LogWriter::publish() {
  const std::uint64_t dropped = runtime_.telemetry_dropped();
  if (dropped > 0 && reported_drops_ == 0) {
    spdlog::warn("flight log: the writer fell behind; rows are dropped (counted in status)");
  }
  reported_drops_ = dropped;
  FlightLogCounts now = closed_;
  if (file_) {
    now.rows_written += file_->counts().rows_written;
    now.rows_lost += file_->counts().rows_lost;
    now.write_errors += file_->counts().write_errors;
    if (!file_->counts().last_error.empty()) now.last_error = file_->counts().last_error;
  }
  std::lock_guard lock(mutex_);
  status_.rows_written = now.rows_written;
  status_.rows_lost = now.rows_lost + dropped;
  status_.write_errors = now.write_errors + open_errors_;
  if (!now.last_error.empty()) status_.last_error = now.last_error;
}

void LogWriter::write(const TelemetryRow& r) {
  if (directory_.empty()) return;
  if (file_ && r.flight != file_flight_) close_file();  // a Disarmed spell shorter than a row
  if (!flying(r.state)) {
    if (file_) {
      file_->add(flight_log_row(r));  // the disarmed row ends its own flight's file
      close_file();
    }
    return;
  }
  if (!file_) open_file(r);
  if (file_) file_->add(flight_log_row(r));
}

void LogWriter::open_file(const TelemetryRow& r) {
  auto file = FlightLogFile::create(directory_,
                                    vehicle_ + "-" + utc_stamp() + "-f" + std::to_string(r.flight),
                                    flight_log_header(), write_);
  if (!file) {
    if (!reported_open_error_) {
      spdlog::warn("flight log: {}; this flight is not logged (logging.directory)",
                   file.error().message);
      reported_open_error_ = true;
    }
    ++open_errors_;
    std::lock_guard lock(mutex_);
    ++status_.write_errors;
    status_.last_error = file.error().message;
    return;
  }
  reported_open_error_ = false;
  file_ = std::move(file).value();
  file_flight_ = r.flight;
  spdlog::info("flight log: {} (flight {}, from t = {:.3f} s)", file_->path(), r.flight, r.t);
  std::lock_guard lock(mutex_);
  ++status_.files;
  status_.file = file_->path();
}

void LogWriter::close_file() {
  if (!file_) return;
  const FlightLogCounts before = file_->counts();
  file_->flush();
  report(file_->path(), before);
  const FlightLogCounts& done = file_->counts();
  if (done.rows_lost > 0) {
    spdlog::warn("flight log: {} closed with {} rows written and {} lost ({})", file_->path(),
                 done.rows_written, done.rows_lost, done.last_error);
  }
  closed_.rows_written += done.rows_written;
  closed_.rows_lost += done.rows_lost;
  closed_.write_errors += done.write_errors;
  if (!done.last_error.empty()) closed_.last_error = done.last_error;
  file_.reset();
  publish();
}

// One warning for the first refused write of a file; the counts say the rest.
void LogWriter::report(const std::string& what, const FlightLogCounts& before) {
  if (!file_) return;
  const FlightLogCounts& now = file_->counts();
  if (now.write_errors > before.write_errors && before.write_errors == 0) {
    spdlog::warn("flight log: writing {} failed: {}; {} rows lost so far (counted in status)", what,
                 now.last_error, now.rows_lost);
  }
}

void LogWriter::write_trial(const TrialRecord& trial) {
  if (directory_.empty() || !trial_json_) return;
  io::Json line = trial_json_(trial);
  if (!line.is_object()) return;
  line["utc"] = utc_stamp();
  line["vehicle"] = vehicle_;
  const std::string text = io::dump_json(line) + "\n";
  std::error_code ec;
  std::filesystem::create_directories(directory_, ec);
  const std::string path = (std::filesystem::path(directory_) / "trials.jsonl").string();
  const int fd = ::open(path.c_str(), O_WRONLY | O_CREAT | O_APPEND | O_CLOEXEC, 0640);
  bool ok = fd >= 0;
  std::string why = ok ? "" : std::strerror(errno);
  if (ok) {
    const ssize_t n =
        write_ ? write_(fd, text.data(), text.size()) : ::write(fd, text.data(), text.size());
    if (n != static_cast<ssize_t>(text.size())) {
      ok = false;
      why = n < 0 ? std::strerror(errno) : "a short write";
      if (n > 0 && ::ftruncate(fd, ::lseek(fd, 0, SEEK_END) - n) != 0) {
        // Could not cut the partial line; the next line still starts on its own.
      }
    }
    ::close(fd);
  }
  std::lock_guard lock(mutex_);
  if (ok) {
    ++status_.trials_written;
  } else {
    ++status_.write_errors;
    status_.last_error = why;
    spdlog::warn("flight log: trial {} not written to {}: {}", trial.number, path, why);
  }
}

FlightLogStatus LogWriter::status() const {
  std::lock_guard lock(mutex_);
  return status_;
}

}  // namespace hoop::daemon
