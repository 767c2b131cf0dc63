#include "daemon/flight_runtime.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>

#include "core/util/check.hpp"

namespace hoop::daemon {

namespace {

using trial::Event;
using trial::State;

// How often command() looks for its answer while it waits.
constexpr std::int64_t kAnswerPollNs = 200'000;

}  // namespace

FlightRuntime::FlightRuntime(flight::FlightSoftware& flight, const RuntimeLimits& limits,
                             io::VehicleLink& link, TrialHooks* hooks, const rt::TimeSource& time)
    : time_(time),
      flight_(flight),
      pipeline_(flight.pipeline()),
      limits_(limits),
      link_(link),
      hooks_(hooks),
      channel_(pipeline_.settings().planner.knots),
      control_(pipeline_, channel_, *this, this, limits.tick_on_mocap ? &control_wake_ : nullptr,
               this),
      // Real time has already passed when the answer is posted: no modelled delay.
      planner_(flight.replanner(), channel_, ComputeDelay{0.0, false}, kPlannerPoll, this),
      radio_(*this, limits.pose_stream) {}

void FlightRuntime::seed_last_trial(const TrialRecord& trial) {
  view_.last_trial = trial;
  snapshot_.store(view_);
}

void FlightRuntime::on_exception(const char* task, double now, const char* what,
                                 bool stopped) noexcept {
  // Every task given this sink has a board (Session checks has_exception_board); the last one
  // takes a name that is not listed rather than none.
  std::size_t i = 0;
  while (i + 1 < kExceptionThreads.size() && std::strcmp(kExceptionThreads[i], task) != 0) ++i;
  ExceptionNote note;
  note.count = ++exception_counts_[i];
  note.t = now;
  note.task = kExceptionThreads[i];
  note.stopped = stopped;
  std::strncpy(note.what, what ? what : "", sizeof note.what - 1);
  exception_boards_[i].store(note);
  if (stopped) kill();  // the radio's stop: it does not need the control loop
}

bool FlightRuntime::has_exception_board(std::string_view task) {
  return std::find(kExceptionThreads.begin(), kExceptionThreads.end(), task) !=
         kExceptionThreads.end();
}

std::array<ExceptionNote, kExceptionThreads.size()> FlightRuntime::exceptions() const {
  std::array<ExceptionNote, kExceptionThreads.size()> notes;
  for (std::size_t i = 0; i < notes.size(); ++i) notes[i] = exception_boards_[i].load();
  return notes;
}

void FlightRuntime::ingest(io::MocapSource& source, const std::atomic<bool>& stop) {
  while (!stop.load(std::memory_order_acquire)) {
    std::optional<flight::MocapFrame> frame;
    const auto failed = [&](const char* what) {
      const std::int64_t now = time_.now_ns();
      on_exception("ingest", static_cast<double>(now) * 1e-9, what, false);
      // A source that throws at once would spin this real-time thread: wait as a receive would.
      time_.sleep_until(now + kIngestWaitNs);
    };
    try {
      frame = source.receive(kIngestWaitNs * 1e-9);
    } catch (const std::exception& e) {
      failed(e.what());
    } catch (...) {
      failed("an exception that is not a std::exception");
    }
    if (!frame) continue;
    const FrameRecord record = to_record(*frame, time_.now_ns());
    frames_.push(record);
    quad_pose_.store({record.capture_time, record.quad});
    rt::wake(radio_wake_);  // the pose goes out at once, not at the radio's next period
    if (limits_.tick_on_mocap) rt::wake(control_wake_);
  }
}

void FlightRuntime::kill() {
  kill_requested_ns_.store(time_.now_ns(), std::memory_order_release);
  stop_now_.store(true, std::memory_order_release);
  kill_pending_.store(true, std::memory_order_release);
  rt::wake(radio_wake_);
}

CommandAck FlightRuntime::command(Event event, double timeout_s, bool dry) {
  // Two producers on the command ring, or two consumers of the answers, lose commands and
  // answers (each caller then timed out on the other's): one caller at a time.
  const std::lock_guard<std::mutex> one_caller(command_mutex_);
  const std::uint64_t seq = ++next_seq_;
  if (!commands_.push({seq, event, dry})) {
    return {seq, false, snapshot().state, "the control loop's command queue is full"};
  }
  const std::int64_t give_up = time_.now_ns() + static_cast<std::int64_t>(timeout_s * 1e9);
  CommandAck ack;
  for (;;) {
    while (acks_.pop(ack)) {
      if (ack.seq == seq) return ack;  // older ones answered commands that timed out
    }
    const std::int64_t now = time_.now_ns();
    if (now >= give_up) {
      return {seq, false, snapshot().state, "the control loop did not answer in time"};
    }
    time_.sleep_until(std::min(give_up, now + kAnswerPollNs));
  }
}

void FlightRuntime::before_tick(double now) {
  // A kill goes before anything queued.
  if (kill_pending_.exchange(false, std::memory_order_acq_rel)) {
    (void)pipeline_.command(Event::kKill);
  }
  // The link's newest report, once a tick: what the arming checks and the link and battery
  // failsafes (in the pipeline) watch, and what a refusal is worded from.
  const io::LinkStatus link = link_status_.load();
  pipeline_.on_vehicle(io::vehicle_health(link));
  CommandMsg m;
  while (commands_.pop(m)) {
    try {
      acks_.push(apply(m, now));
    } catch (...) {
      // Answered, so that the operator hears why rather than a timeout; the tick's failsafe
      // (ControlTask::run) follows. The command may have taken effect before the throw.
      acks_.push(
          {m.seq, false, pipeline_.state(), "an exception in the control loop (the log has it)"});
      throw;
    }
  }

  FrameRecord r;
  while (frames_.pop(r)) {
    newest_received_ns_ = r.received_ns;
    const flight::MocapFrame frame = from_record(r);
    observe(frame, flight_.on_mocap(frame));
  }
  if (!started_) {
    // Nothing is sent until the pipeline knows whether the vehicle stands or flies.
    const flight::Startup found = pipeline_.start_up(now);
    if (found == flight::Startup::kInTheAir) {
      airborne_pending_.store(true, std::memory_order_release);
    }
    started_ = found != flight::Startup::kWaiting;
  }
}

CommandAck FlightRuntime::apply(const CommandMsg& m, double now) {
  const std::uint64_t seq = m.seq;
  const Event event = m.event;
  const State state = pipeline_.state();
  auto refuse = [&](std::string_view why) { return CommandAck{seq, false, state, why}; };
  if (event == Event::kTrigger && hooks_ && state == State::kHovering) {
    const std::string_view why = hooks_->trigger_refusal();
    if (!why.empty()) return refuse(why);
  }
  const auto next = flight_.command(event, m.dry);
  if (!next) return refuse(next.error().reason);
  if (event == Event::kTrigger) {
    if (hooks_) hooks_->on_trigger(now);
    trigger_pending_.store(true, std::memory_order_release);
  }
  return {seq, true, *next, {}};
}

void FlightRuntime::observe(const flight::MocapFrame& f, flight::MocapEstimator::Taken taken) {
  auto keep = [](BodyStatus& b, const flight::BodyPose& pose) {
    for (int i = 0; i < 3; ++i) b.position[i] = pose.position[i];
    const Eigen::Vector4d q = pose.attitude.coeffs();  // x, y, z, w
    for (int i = 0; i < 4; ++i) b.attitude[i] = q[i];
  };
  // Only a pose the pipeline took (its outlier gate's verdict), as age and tracked are; the
  // trial is scored on the same poses, so a marker swap is no crossing or passage.
  if (taken.quad) keep(view_.quad, f.quad);
  if (taken.hoop) keep(view_.hoop, f.hoop);
}

void FlightRuntime::send(double t, const firmware::LegacySetpoint& setpoint) {
  if (!started_) return;  // held back until the vehicle's state is known
  // The frame this setpoint is the first to use, for the frame-to-link latency.
  const std::int64_t fresh = newest_received_ns_ != consumed_received_ns_ ? newest_received_ns_ : 0;
  consumed_received_ns_ = newest_received_ns_;
  setpoints_.push({t, setpoint, fresh});
  rt::wake(radio_wake_);
}

void FlightRuntime::on_plan(const slq::Plan& plan) {
  if (!plan.valid || plan.knots() <= 0) return;
  flight_.on_plan(plan);
  const int knots = plan.knots();
  const int stride = (knots + PlanPath::kPoints - 2) / (PlanPath::kPoints - 1);
  ++path_.number;
  path_.t0 = plan.t0;
  path_.dt = plan.dt * stride;
  path_.count = 0;
  for (int k = 0; k <= knots && path_.count < PlanPath::kPoints; k += stride) {
    const auto& x = plan.states[static_cast<std::size_t>(k)];
    for (int i = 0; i < 3; ++i) path_.xyz[path_.count][i] = x[model::kPos + i];
    ++path_.count;
  }
  plan_path_.store(path_);
}

void FlightRuntime::after_tick(double now, const firmware::LegacySetpoint& setpoint) {
  // A trial that ended is recorded at once, so that `hoopctl trial` has it.
  (void)flight_.after_tick(now, view_.last_trial);

  const flight::MocapEstimator& seen = pipeline_.estimator();
  auto body = [&](BodyStatus& b, const estimation::VelocityObserver& o, bool tracked) {
    b.age = o.has_sample() ? now - o.last_time() : -1.0;
    b.tracked = tracked;
  };
  body(view_.quad, seen.quad_position(), seen.quad_fresh(now));
  body(view_.hoop, seen.hoop_position(), seen.hoop_seen(now));
  const bool changed = pipeline_.state() != view_.state;
  if (changed) {
    if (view_.state == State::kDisarmed) ++view_.flight;  // armed, or taken over
    const bool faulted = pipeline_.stats().faults != view_.faults;
    transitions_.push({now, view_.state, pipeline_.state(),
                       faulted ? flight::describe(pipeline_.stats().last_fault) : ""});
  }
  view_.t = now;
  view_.state = pipeline_.state();
  ++view_.ticks;
  view_.frames = frames_.popped();
  view_.frames_dropped = frames_.dropped();
  view_.setpoints_dropped = setpoints_.dropped();
  view_.replans = pipeline_.stats().replans;
  view_.faults = pipeline_.stats().faults;
  snapshot_.store(view_);
  // A state's first tick is always a row, so that every state a flight passes through is in
  // its log: Armed can last less than a row's period when the take-off follows the arm.
  if (limits_.telemetry_every > 0 && (changed || view_.ticks % limits_.telemetry_every == 0)) {
    TelemetryRow row;
    row.t = now;
    row.flight = view_.flight;
    row.state = view_.state;
    row.quad_valid = view_.quad.tracked;
    row.hoop_valid = view_.hoop.tracked;
    for (int i = 0; i < 3; ++i) {
      row.quad[i] = view_.quad.position[i];
      row.hoop[i] = view_.hoop.position[i];
    }
    row.setpoint = setpoint;
    row.decisions = pipeline_.last_tick();
    telemetry_.push(row);
  }
}

void FlightRuntime::RadioTask::run(double now) {
  // An exception from the link (its driver, a codec's check) is reported, and the link is
  // published as lost until a setpoint goes out again: the link-loss failsafe lands (a link
  // that cannot send is no link, whatever its own status says). The next run tries again.
  const auto failed = [&](const char* what) {
    r_.on_exception(name(), now, what, false);
    failing_ = true;
    io::LinkStatus lost = r_.link_status_.load();
    lost.alive = false;
    r_.link_status_.store(lost);
  };
  try {
    service(now);
  } catch (const std::exception& e) {
    failed(e.what());
  } catch (...) {
    failed("an exception that is not a std::exception");
  }
}

void FlightRuntime::RadioTask::service(double now) {
  io::VehicleLink& link = r_.link_;
  if (r_.stop_now_.exchange(false, std::memory_order_acq_rel)) {
    // Stopped before the stop is sent: a send that throws is tried again within 10 ms below.
    stopped_ = true;
    stopped_at_ = now;
    last_stop_ = now;
    link.send_stop(now);
    const std::int64_t asked = r_.kill_requested_ns_.load(std::memory_order_acquire);
    r_.kill_to_stop_ms_.store(static_cast<double>(r_.time_.now_ns() - asked) * 1e-6,
                              std::memory_order_release);
  }
  Sent s;
  while (r_.setpoints_.pop(s)) {
    // After a kill nothing but stops goes out, so that a setpoint computed before it cannot
    // start the motors again; it ends once the operator has disarmed.
    if (stopped_) continue;
    // Read after the pop: the control thread raises it before it pushes the take-over's first
    // setpoint, so that setpoint cannot overtake it (read before the pop, it could, and the
    // link led with its thrust-lock zero in mid-air: the fault harness's restart case).
    if (r_.airborne_pending_.exchange(false, std::memory_order_acq_rel)) link.resume_airborne();
    link.send(s.t, s.setpoint);
    failing_ = false;
    if (s.frame_received_ns != 0) {
      frame_to_link_.record(r_.time_.now_ns() - s.frame_received_ns);
      if (frame_to_link_.count() % 10 == 1) r_.frame_to_link_.store(rt::summarize(frame_to_link_));
    }
  }
  if (stopped_) {
    // A tick that began after the stop and found the vehicle disarmed: the operator disarmed.
    const ControlSnapshot tick = r_.snapshot_.load();
    if (tick.t > stopped_at_ && tick.state == State::kDisarmed) {
      stopped_ = false;
    } else if (now - last_stop_ >= 0.01) {
      link.send_stop(now);
      last_stop_ = now;
    }
  }
  if (r_.trigger_pending_.exchange(false, std::memory_order_acq_rel)) link.notify_trigger(now);
  std::uint64_t version = 0;
  const QuadPoseRecord q = r_.quad_pose_.load(version);
  if (version != pose_version_) {
    pose_version_ = version;
    poses_.on_frame(q.capture_time, from_record(q.quad));
  }
  if (const auto pose = poses_.due(now)) link.send_pose(now, *pose);
  link.service(now);
  if (++runs_ % 10 == 0) {
    io::LinkStatus status = link.status(now);
    status.alive = status.alive && !failing_;
    r_.link_status_.store(status);
  }
}

}  // namespace hoop::daemon
