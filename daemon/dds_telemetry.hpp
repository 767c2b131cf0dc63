#pragma once
// The DDS side path of docs/design.md "The loop": a non-real-time thread that reads the control
// task's boards (snapshot, plan path, link status) and publishes them with io's
// TelemetryPublisher: both bodies' poses at telemetry.pose_rate_hz while they are tracked, each
// new plan once, the state when it changes (and once a second), each trial when it ends.
// It never blocks the flight threads: it only reads latest-value boards.

#include <atomic>
#include <cstdint>
#include <memory>

#include "daemon/flight_runtime.hpp"
#include "daemon/rt/clock.hpp"
#include "io/dds/telemetry_publisher.hpp"

namespace hoop::daemon {

// The hoopd/msg/State sample of `snapshot` and `link`, made from the status answer: each State
// field that io/status/status_keys.hpp says a status key feeds takes that key's value in
// status_json() (ms as s), so the DDS State and `hoopctl status` cannot say different things;
// the DDS-only fields (daemon_time, armed, flying) come from the snapshot. Throws for a
// described key the answer lacks, or a described DDS field this does not fill (one added to
// the description and the IDL but not here): StatusKeys tests would.
io::StateSample state_sample(const ControlSnapshot& snapshot, const io::LinkStatus& link);

class DdsTelemetry {
 public:
  DdsTelemetry(const FlightRuntime& runtime, const rt::DaemonClock& clock,
               std::unique_ptr<io::TelemetryPublisher> publisher, double pose_rate_hz);
  // The thread's body, until `stop`.
  void run(const std::atomic<bool>& stop);
  // One round at daemon time `now` (what run() does each period; tests call it directly).
  void publish(double now);
  const io::TelemetryPublisher& publisher() const { return *publisher_; }

 private:
  static constexpr double kStateEvery = 1.0;  // s: the state is republished at least this often

  const FlightRuntime& runtime_;
  const rt::DaemonClock& clock_;
  std::unique_ptr<io::TelemetryPublisher> publisher_;
  double period_;
  std::uint64_t last_ticks_ = 0;
  std::uint64_t last_plan_ = 0;
  std::uint64_t last_trial_ = 0;
  bool state_sent_ = false;
  trial::State last_state_ = trial::State::kDisarmed;
  double state_sent_at_ = 0.0;
};

}  // namespace hoop::daemon
