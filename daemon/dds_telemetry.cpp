#include "daemon/dds_telemetry.hpp"

#include <time.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/scoring/crossing_scorer.hpp"
#include "daemon/rt/clock.hpp"
#include "daemon/status_json.hpp"
#include "io/status/status_keys.hpp"

namespace hoop::daemon {

namespace {

flight::BodyPose pose_of(const BodyStatus& b) {
  flight::BodyPose p;
  p.valid = b.tracked;
  p.position = {b.position[0], b.position[1], b.position[2]};
  p.attitude = Eigen::Quaterniond(b.attitude[3], b.attitude[0], b.attitude[1], b.attitude[2]);
  return p;
}

// A described key's path (objects joined by '.') as a JSON pointer (RFC 6901: "/quad/age_ms").
io::Json::json_pointer pointer_to(std::string_view path) {
  std::string p = "/" + std::string(path);
  std::replace(p.begin(), p.end(), '.', '/');
  return io::Json::json_pointer(p);
}

// A status value as a number: null (not known) is NaN.
double number_of(const io::Json& v) {
  return v.is_number() ? v.get<double>() : NAN;
}

}  // namespace

io::StateSample state_sample(const ControlSnapshot& s, const io::LinkStatus& link) {
  const io::Json status = status_json({}, 0.0, s, link, {}, -1.0, {}, std::nullopt);
  io::StateSample st;
  st.time_s = s.t;
  st.armed = s.state != trial::State::kDisarmed;
  st.flying = trial::is_flying(s.state);
  for (const status::Key& k : status::kKeys) {
    if (k.dds.empty()) continue;
    const io::Json& v = status.at(pointer_to(k.path));  // throws for a key the answer lacks
    if (k.dds == "state") {
      st.state = v.get<std::string>();
    } else if (k.dds == "mocap_fresh") {
      st.mocap_fresh = v.get<bool>();
    } else if (k.dds == "mocap_age") {
      st.mocap_age_s = number_of(v) * status::dds_scale(k);
    } else if (k.dds == "link_alive") {
      st.link_alive = v.get<bool>();
    } else if (k.dds == "link_quality") {
      st.link_quality = number_of(v) * status::dds_scale(k);
    } else if (k.dds == "battery_voltage") {
      st.battery_v = number_of(v) * status::dds_scale(k);
    } else {
      throw std::logic_error("the DDS State field " + std::string(k.dds) + " is not filled");
    }
  }
  return st;
}

DdsTelemetry::DdsTelemetry(const FlightRuntime& runtime, const rt::DaemonClock& clock,
                           std::unique_ptr<io::TelemetryPublisher> publisher, double pose_rate_hz)
    : runtime_(runtime),
      clock_(clock),
      publisher_(std::move(publisher)),
      period_(1.0 / pose_rate_hz) {}

void DdsTelemetry::publish(double now) {
  const ControlSnapshot s = runtime_.snapshot();
  if (s.ticks != last_ticks_) {
    last_ticks_ = s.ticks;
    // Stamped with the newer body's capture time: both positions are the latest seen.
    const double age =
        std::min(s.quad.age < 0 ? 1e9 : s.quad.age, s.hoop.age < 0 ? 1e9 : s.hoop.age);
    if (s.quad.tracked || s.hoop.tracked) {
      (void)publisher_->publish_poses(s.t - age, pose_of(s.quad), pose_of(s.hoop));
    }
  }

  const PlanPath path = runtime_.plan_path();
  if (path.number != last_plan_ && path.count > 0) {
    last_plan_ = path.number;
    std::vector<Eigen::Vector3d> points(static_cast<std::size_t>(path.count));
    for (int k = 0; k < path.count; ++k) {
      points[static_cast<std::size_t>(k)] = {path.xyz[k][0], path.xyz[k][1], path.xyz[k][2]};
    }
    (void)publisher_->publish_plan(path.t0, points);
  }

  if (!state_sent_ || s.state != last_state_ || now - state_sent_at_ >= kStateEvery) {
    const io::StateSample st = state_sample(s, runtime_.link_status());
    if (publisher_->publish_state(st)) {
      state_sent_ = true;
      last_state_ = s.state;
      state_sent_at_ = now;
    }
  }

  if (s.last_trial.number != last_trial_) {
    last_trial_ = s.last_trial.number;
    io::TrialSample t;
    t.time_s = s.last_trial.ended_at;
    t.index = static_cast<int>(s.last_trial.number);
    t.outcome = scoring::to_string(static_cast<scoring::Outcome>(s.last_trial.outcome));
    t.crossed = s.last_trial.crossed;
    t.crossing_error_m = s.last_trial.error;
    t.crossing_time_s = s.last_trial.crossing_time;
    t.replans = s.last_trial.replans;
    (void)publisher_->publish_trial(t);
  }
}

void DdsTelemetry::run(const std::atomic<bool>& stop) {
  const std::int64_t step = static_cast<std::int64_t>(period_ * 1e9);
  std::int64_t next = rt::monotonic_ns();
  while (!stop.load(std::memory_order_acquire)) {
    publish(clock_.seconds(rt::monotonic_ns()));
    next += step;
    const std::int64_t now = rt::monotonic_ns();
    if (next < now) next = now;  // behind (a slow write): no burst to catch up
    timespec ts{static_cast<time_t>(next / 1'000'000'000), static_cast<long>(next % 1'000'000'000)};
    clock_nanosleep(CLOCK_MONOTONIC, TIMER_ABSTIME, &ts, nullptr);
  }
}

}  // namespace hoop::daemon
