#include "daemon/log_writer.hpp"

#include <spdlog/spdlog.h>
#include <time.h>

#include <filesystem>

namespace hoop::daemon {

LogWriter::LogWriter(FlightRuntime& runtime, std::string directory, std::string vehicle)
    : runtime_(runtime), directory_(std::move(directory)), vehicle_(std::move(vehicle)) {}

void LogWriter::run(const std::atomic<bool>& stop) {
  TelemetryRow row;
  for (;;) {
    const bool last = stop.load(std::memory_order_acquire);
    while (runtime_.take_telemetry(row)) write(row);
    if (last) break;
    const timespec nap{0, 20'000'000};
    nanosleep(&nap, nullptr);
  }
  if (out_.is_open()) out_.close();
  if (runtime_.telemetry_dropped() > 0) {
    spdlog::warn("flight log: {} rows dropped (the writer fell behind)",
                 runtime_.telemetry_dropped());
  }
}

void LogWriter::open_file(double t) {
  std::error_code ec;
  std::filesystem::create_directories(directory_, ec);
  const std::time_t now = std::time(nullptr);
  std::tm utc{};
  gmtime_r(&now, &utc);
  char stamp[32];
  std::strftime(stamp, sizeof stamp, "%Y%m%dT%H%M%SZ", &utc);
  path_ = (std::filesystem::path(directory_) / (vehicle_ + "-" + stamp + ".csv")).string();
  out_.open(path_);
  if (!out_) {
    spdlog::warn("flight log: cannot write {} ({}); flights are not logged (logging.directory)",
                 path_, ec ? ec.message() : "open failed");
    broken_ = true;
    return;
  }
  out_ << "t,state,quad_tracked,quad_x,quad_y,quad_z,hoop_tracked,hoop_x,hoop_y,hoop_z,"
          "roll_deg,pitch_deg,yaw_rate_deg_s,thrust,replans,plan\n";
  spdlog::info("flight log: {} (from t = {:.3f} s)", path_, t);
}

void LogWriter::write(const TelemetryRow& r) {
  if (broken_ || directory_.empty()) return;
  const bool flying = r.state != trial::State::kDisarmed && r.state != trial::State::kArmed;
  if (!out_.is_open()) {
    if (!flying) return;
    open_file(r.t);
    if (broken_) return;
  }
  out_ << fmt::format(
      "{:.4f},{},{:d},{:.4f},{:.4f},{:.4f},{:d},{:.4f},{:.4f},{:.4f},{:.3f},{:.3f},"
      "{:.3f},{},{},{:d}\n",
      r.t, trial::to_string(r.state), r.quad_valid, r.quad[0], r.quad[1], r.quad[2], r.hoop_valid,
      r.hoop[0], r.hoop[1], r.hoop[2], r.setpoint.roll_deg, r.setpoint.pitch_deg,
      r.setpoint.yaw_rate_deg_s, r.setpoint.thrust, r.replans, r.plan);
  if (r.state == trial::State::kDisarmed) {
    out_.close();
  }
}

}  // namespace hoop::daemon
