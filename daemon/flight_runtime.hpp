#pragma once
// The flight software of the real-time daemon, wired for threads (docs/design.md "The loop"): the
// control task (pipeline tick, operator commands, trial scoring, state published), the planner
// task, the radio task and the ingest loop, and everything that passes between them: frames
// through a ring (ingest → control), plans through a LockFreePlanChannel, setpoints through a
// ring (control → radio), commands and their answers through rings (control socket ↔
// control), the state on a latest-value board. The schedulers and threads that run them are
// the caller's (daemon/session.cpp); so is the flight software itself (core/flight/
// flight_software.hpp: the pipeline, the replanner and the trial's score), which the tasks run
// and which this only carries to them. Nothing here allocates after construction.

#include <array>
#include <atomic>
#include <cstdint>
#include <mutex>
#include <string_view>

#include "config/runtime_settings.hpp"
#include "core/flight/flight_software.hpp"
#include "daemon/ack_reason.hpp"
#include "daemon/flight_tasks.hpp"
#include "daemon/frame_record.hpp"
#include "daemon/lockfree_plan_channel.hpp"
#include "daemon/rt/clock.hpp"
#include "daemon/rt/histogram.hpp"
#include "daemon/rt/latest_value.hpp"
#include "daemon/rt/spsc_ring.hpp"
#include "daemon/rt/task_stats.hpp"
#include "daemon/rt/time_source.hpp"
#include "daemon/rt/wake.hpp"
#include "io/mocap_source.hpp"
#include "io/vehicle_link.hpp"

namespace hoop::daemon {

struct BodyStatus {
  // What the pipeline believes (flight::MocapEstimator), not the raw frames: a pose its
  // outlier gate refused changes none of these.
  bool tracked = false;  // its last believed pose within failsafes.mocap_stale
  double age = -1.0;     // s since that pose was captured; -1 = never seen
  double position[3] = {0, 0, 0};
  double attitude[4] = {0, 0, 0, 1};  // x, y, z, w: body to world
};

// The positions of the plan being flown, thinned to at most kPoints (for telemetry: a plan
// of 300 knots is drawn as well by 61 points, and the board stays small).
struct PlanPath {
  static constexpr int kPoints = 61;
  std::uint64_t number = 0;  // plans so far; 0 = none yet
  double t0 = 0.0;           // s (daemon clock) of the first point
  double dt = 0.0;           // s between points
  int count = 0;
  double xyz[kPoints][3] = {};
};

// The last trial's result by the daemon's own scoring (core/scoring/trial_follower.hpp).
using scoring::TrialRecord;

struct ControlSnapshot {
  double t = 0.0;
  trial::State state = trial::State::kDisarmed;
  std::uint64_t flight = 0;  // flights begun (arms and take-overs) this session
  std::uint64_t ticks = 0;
  BodyStatus quad, hoop;
  std::uint64_t frames = 0, frames_dropped = 0, setpoints_dropped = 0;
  int replans = 0, faults = 0;
  TrialRecord last_trial;
};

struct CommandAck {
  std::uint64_t seq = 0;
  bool ok = false;
  trial::State state = trial::State::kDisarmed;
  AckReason reason;
};

// A change of the trial state, as the control task saw it (for the log).
struct Transition {
  double t = 0.0;
  trial::State from = trial::State::kDisarmed, to = trial::State::kDisarmed;
  std::string_view fault;  // why, when a fault caused it (static text)
};

// One row of the flight log (daemon/log_writer.hpp), taken in the control thread.
struct TelemetryRow {
  double t = 0.0;
  std::uint64_t flight = 0;  // 1 from the first arm (or take-over) on; each flight its file
  trial::State state = trial::State::kDisarmed;
  bool quad_valid = false, hoop_valid = false;
  double quad[3] = {0, 0, 0}, hoop[3] = {0, 0, 0};  // last valid positions
  firmware::LegacySetpoint setpoint;                // as sent
  flight::TickRecord decisions;  // what the pipeline decided (core/flight/tick_record.hpp)
};

// The runtime's limits, from the config (config/runtime_settings.hpp: runtime_limits()).
using config::RuntimeLimits;

// The last exception one thread of the runtime caught (ExceptionSink), for the log.
struct ExceptionNote {
  std::uint64_t count = 0;  // caught so far on this thread
  double t = 0.0;           // s (the task's clock) of the last
  const char* task = "";    // "control", "planner", "radio" or "ingest" (static)
  bool stopped = false;     // the failsafe stopped the motors
  char what[160] = {};      // its text, cut to fit
};
// The threads that report exceptions, in the order of FlightRuntime::exceptions().
inline constexpr std::array<const char*, 5> kExceptionThreads{"control", "planner", "radio",
                                                              "ingest", "world"};

// The newest frame's quad pose as plain words (ingest → radio thread).
struct QuadPoseRecord {
  double capture_time = 0.0;
  PoseRecord quad;
};

// What a trigger does beyond the state machine: in simulation, the simulated thrower throws.
class TrialHooks {
 public:
  virtual ~TrialHooks() = default;
  // Non-empty: why a trigger is refused (static text).
  virtual std::string_view trigger_refusal() const { return {}; }
  virtual void on_trigger(double /*now*/) {}
};

class FlightRuntime final : private ControlHooks, private SetpointSink, private ExceptionSink {
 public:
  static constexpr double kPlannerPoll = 0.002;              // s: a request waits at most this
  static constexpr std::int64_t kIngestWaitNs = 50'000'000;  // a receive's longest wait
  // s: the link's service period; a setpoint wakes the radio thread at once.
  static constexpr double kRadioPeriod = 0.001;

  // `flight` is run by the control task (the pipeline and the trial's score) and the planner
  // task (the replanner); `time` stamps frames, times kills and bounds command(): the system's
  // clock in the daemon, virtual time in tests. Both must outlive the runtime.
  FlightRuntime(flight::FlightSoftware& flight, const RuntimeLimits& limits, io::VehicleLink& link,
                TrialHooks* hooks, const rt::TimeSource& time = rt::system_time());

  Task& control_task() { return control_; }
  Task& planner_task() { return planner_; }
  Task& radio_task() { return radio_; }
  // Where the scheduler reports an exception that left a task's body, and the simulated
  // world its own: each on the thread it happened on, onto that thread's board. Only for the
  // tasks named in kExceptionThreads (has_exception_board): a board has one writer.
  ExceptionSink& exception_sink() { return *this; }
  static bool has_exception_board(std::string_view task);
  // The ingest thread's body: every frame from `source` into the control task's ring. An
  // exception from the source is reported (exceptions()), the loop waits as a receive would and
  // goes on: a source that keeps failing is stale mocap, which the pipeline's failsafe handles.
  void ingest(io::MocapSource& source, const std::atomic<bool>& stop);

  // Any thread: motors off now. The radio thread sends the stop within its next period and
  // sends nothing else until the vehicle is disarmed; the control task enters Emergency.
  void kill();
  // Any thread but the tasks': an operator command, answered by the control task within
  // `timeout_s` (on the time source: it waits in its sleep_until). `dry`: a trigger for a
  // dry-run trial (FlightPipeline::command). The daemon has two callers, the control socket's
  // thread and the main thread (SIGTERM's landing); they are served one at a time, each
  // command with its answer, so one may wait for another's (at most its timeout, 0.25 s in
  // the daemon). The rings stay single-producer, single-consumer, and the control task takes
  // no lock.
  CommandAck command(trial::Event event, double timeout_s, bool dry = false);

  ControlSnapshot snapshot() const { return snapshot_.load(); }
  // Any thread: the last exception each thread caught (count 0: none), in the order of
  // kExceptionThreads. The control task's first is its failsafe (a landing in flight), its
  // second in a row a kill.
  std::array<ExceptionNote, kExceptionThreads.size()> exceptions() const;
  io::LinkStatus link_status() const { return link_status_.load(); }
  // The control loop's health, for the watchdog: ticks so far and the last tick's time.
  std::uint64_t heartbeat() const { return snapshot().ticks; }
  double last_tick() const { return snapshot().t; }
  // Before the tasks start: the last trial of an earlier session (SIGHUP), so that it is still
  // shown until the next one.
  void seed_last_trial(const TrialRecord& trial);
  // One thread only (the log's): the next state change, in order; a full ring drops and
  // counts (transitions_dropped()).
  bool take_transition(Transition& t) { return transitions_.pop(t); }
  // One thread only (the log writer's): the next telemetry row; a full ring drops and counts.
  bool take_telemetry(TelemetryRow& row) { return telemetry_.pop(row); }
  std::uint64_t telemetry_dropped() const { return telemetry_.dropped(); }
  // Any thread: the plan being flown (number 0 before the first).
  PlanPath plan_path() const { return plan_path_.load(); }
  std::uint64_t transitions_dropped() const { return transitions_.dropped(); }
  // Ingest took a frame → the first setpoint computed from it handed to the link (by the radio
  // thread), over the session.
  rt::DurationSummary frame_to_link() const { return frame_to_link_.load(); }
  // From the last kill() to the stop handed to the link (ms); -1 before any kill.
  double kill_to_stop_ms() const { return kill_to_stop_ms_.load(std::memory_order_acquire); }

 private:
  struct CommandMsg {
    std::uint64_t seq;
    trial::Event event;
    bool dry;
  };
  struct Sent {
    double t;
    firmware::LegacySetpoint setpoint;
    std::int64_t frame_received_ns;  // of the newest frame it was computed from; 0 = none new
  };
  class RadioTask final : public Task {
   public:
    RadioTask(FlightRuntime& r, const flight::PoseStreamSettings& poses) : r_(r), poses_(poses) {}
    const char* name() const override { return "radio"; }
    double period() const override { return kRadioPeriod; }
    void run(double now) override;  // never throws (see service)
    const std::atomic<std::uint32_t>* wake_word() const override { return &r_.radio_wake_; }

   private:
    void service(double now);
    FlightRuntime& r_;
    bool stopped_ = false;  // after a kill, until the vehicle is disarmed
    bool failing_ = false;  // an exception since the last setpoint that went out
    double stopped_at_ = 0.0, last_stop_ = 0.0;
    int runs_ = 0;
    rt::Histogram frame_to_link_;
    flight::PoseStream poses_;
    std::uint64_t pose_version_ = 0;  // of quad_pose_, last taken
  };

  void before_tick(double now) override;
  void after_tick(double now, const firmware::LegacySetpoint& setpoint) override;
  void send(double t, const firmware::LegacySetpoint& setpoint) override;
  void on_plan(const slq::Plan& plan) override;
  void on_exception(const char* task, double now, const char* what, bool stopped) noexcept override;
  CommandAck apply(const CommandMsg& m, double now);
  void observe(const flight::MocapFrame& frame, flight::MocapEstimator::Taken taken);

  const rt::TimeSource& time_;
  flight::FlightSoftware& flight_;
  flight::FlightPipeline& pipeline_;  // flight_'s, for the control thread
  RuntimeLimits limits_;
  io::VehicleLink& link_;
  TrialHooks* hooks_;
  LockFreePlanChannel channel_;
  ControlTask control_;
  PlannerTask planner_;
  RadioTask radio_;

  rt::SpscRing<FrameRecord, 256> frames_;
  rt::SpscRing<Sent, 64> setpoints_;
  rt::SpscRing<CommandMsg, 16> commands_;
  rt::SpscRing<CommandAck, 16> acks_;
  rt::SpscRing<Transition, 64> transitions_;
  rt::SpscRing<TelemetryRow, 1024> telemetry_;
  rt::LatestValue<ControlSnapshot> snapshot_;
  rt::LatestValue<PlanPath> plan_path_;
  PlanPath path_;  // the control thread's, published by copy
  rt::LatestValue<io::LinkStatus> link_status_;
  // ingest → radio: the newest frame's quad pose, for the external-pose stream.
  rt::LatestValue<QuadPoseRecord> quad_pose_;
  rt::LatestValue<rt::DurationSummary> frame_to_link_;
  // A board per thread, each written by its own thread only (LatestValue's one writer).
  std::array<rt::LatestValue<ExceptionNote>, kExceptionThreads.size()> exception_boards_;
  std::array<std::uint64_t, kExceptionThreads.size()> exception_counts_{};  // each its thread's
  std::atomic<std::uint32_t> control_wake_{0}, radio_wake_{0};
  std::atomic<bool> kill_pending_{false}, stop_now_{false};
  std::atomic<bool> trigger_pending_{false};   // control → radio: tell the link (notify_trigger)
  std::atomic<bool> airborne_pending_{false};  // control → radio: link.resume_airborne()
  std::atomic<std::int64_t> kill_requested_ns_{0};
  std::atomic<double> kill_to_stop_ms_{-1.0};
  std::mutex command_mutex_;    // one caller of command() at a time
  std::uint64_t next_seq_ = 0;  // under command_mutex_

  // The control thread's own.
  ControlSnapshot view_;
  bool started_ = false;  // the pipeline's start_up() has decided: setpoints go out
  std::int64_t newest_received_ns_ = 0, consumed_received_ns_ = 0;
};

}  // namespace hoop::daemon
