#pragma once
// The whole daemon's configuration as plain values. The YAML keys, their ranges and which are
// required are described once, in schema_visit.hpp; the loader, the writer and the summary all
// work from that description.
//
// Defaults are the values of config/sim.yaml (a test holds the two together), so a config file
// need only say what differs. The keys that describe a site and have no safe default are
// required: transports.mocap, transports.link, trial.start, trial.goal and trial.geofence.
// The core structs embedded here whole (model::QuadParams, control::TrackingGains,
// slq::SolverKnobs) carry no defaults of their own (their numbers are NaN until the config
// fills them): theirs are given here, where the schema embeds them, with their reasons.

#include <Eigen/Core>
#include <cstdint>
#include <string>

#include "core/control/tracking_gains.hpp"
#include "core/firmware/release.hpp"
#include "core/flight/crossing_time.hpp"
#include "core/model/quad_params.hpp"
#include "core/slq/slq_settings.hpp"
#include "core/trial/state_machine.hpp"

namespace hoop::config {

using Vec3 = Eigen::Vector3d;

// Per-motor thrust map and motor dynamics of the real vehicle, for the simulated plant and the
// tracking loop's inverse thrust map (docs/protocols/crazyflie.md "Rotors").
struct RotorConfig {
  // N per motor = a p² + b p + c for PWM p in [0, 65535] (Förster 2015).
  Vec3 thrust_coefficients{2.130295e-11, 1.032633e-6, 5.484560e-4};
  double yaw_torque_per_thrust = 0.006;  // m
  double time_constant = 0.0625;         // s, first-order motor lag (Förster; firmware INDI model)
  double arm_length = 0.046;             // m, motor to centre
  bool operator==(const RotorConfig&) const = default;
};

struct VehicleConfig {
  std::string name = "cf1";  // namespaces DDS topics and logs; [A-Za-z0-9_]
  // The planning model's vehicle: the Crazyflie 2.x with mocap markers
  // (docs/protocols/crazyflie.md).
  model::QuadParams model{
      .mass = 0.032,  // kg; 27 g bare + markers, as the paper scales it
      // Principal moments of inertia Ixx, Iyy, Izz (kg m^2), Förster 2015.
      .inertia = {16.57e-6, 16.66e-6, 29.26e-6},
      // Translational drag A (N s/m, diagonal, world frame): the rotor-drag coefficients of
      // docs/protocols/crazyflie.md times the summed rotor speed at hover for 32 g (about
      // 8200 rad/s).
      .drag = {7.5e-3, 7.5e-3, 8.5e-3},
      .gravity = 9.81,  // m/s^2
      // N. On the default power path (linear_0.120) the legacy setpoint's 60000 cap gives
      // 4 x 0.1099 = 0.4395 N: 0.43 leaves the tracking loop 0.0095 N (3 % of the 0.314 N
      // hover) and the plan a thrust-to-weight of 1.37, which a climb of 0.8 m needs
      // (docs/configuration.md, "Thrust and tilt limits").
      .thrust_max = 0.43,
      // N. The paper's bound was 0, and its plans cut the thrust to dive: at a legacy command
      // under the firmware's 1000 cut the motors stop, and with them the attitude loop, which
      // steers by thrust differences. A descent's first plan did that, and the vehicle,
      // uncontrolled, went on to 66° of pitch against a commanded 40°. 0.15 N is about half
      // the hover thrust.
      .thrust_min = 0.15,
      .torque_max = {0.01, 0.01, 0.002},  // N m
  };
  double radius = 0.065;  // m, collision radius including propellers
  // What a legacy thrust command means on the vehicle's firmware (core/firmware/release.hpp);
  // the link refuses to arm a vehicle whose release runs another one.
  firmware::PowerPath power_path = firmware::PowerPath::kLinear120;
  RotorConfig rotor;
  bool operator==(const VehicleConfig&) const = default;
};

struct EstimationConfig {
  double cutoff_hz = 10.0;  // velocity observers' first-order low-pass
  double max_gap = 0.1;     // s; a longer gap between frames resets an observer
  // Factor applied to the hoop's observed horizontal velocity in the projectile prediction.
  double horizontal_velocity_factor = 1.0;
  // Learn the thrust scale in hover before the throw (core/estimation/thrust_scale.hpp), so a
  // mass or battery error is no altitude error in the dash; off, the nominal map is flown.
  bool learn_thrust_scale = true;
  bool operator==(const EstimationConfig&) const = default;
};

// Diagonal weights on the state's four 3-vectors.
struct StateWeights {
  Vec3 position{0, 0, 0};
  Vec3 attitude{0, 0, 0};
  Vec3 velocity{0, 0, 0};
  Vec3 rates{0, 0, 0};
  bool operator==(const StateWeights&) const = default;
};

struct InputWeights {
  double thrust = 0;
  Vec3 torque{0, 0, 0};
  bool operator==(const InputWeights&) const = default;
};

struct PlannerWeights {
  StateWeights q{{0.5, 0.5, 0.5}, {0.1, 0.1, 0.1}, {0.2, 0.2, 0.2}, {0.01, 0.01, 0.01}};
  InputWeights r{10.0, {2e4, 2e4, 2e4}};
  StateWeights h{{200, 200, 200}, {10, 10, 10}, {50, 50, 50}, {1, 1, 1}};
  StateWeights w_p{{2000, 2000, 2000}, {0, 0, 0}, {5, 5, 5}, {0, 0, 0}};
  bool operator==(const PlannerWeights&) const = default;
};

struct CommitRule {
  int after_replans = 20;  // stop replanning after this many replans ...
  double window = 0.05;    // ... or once t_wp is closer than this (s)
  bool operator==(const CommitRule&) const = default;
};

struct PlannerConfig {
  double horizon = 3.0;         // s
  double step = 0.01;           // s; horizon / step knots, at most 1000
  int iterations = 1;           // SLQ iterations per replan (the paper: 1)
  double tolerance = 1e-4;      // stop early when the relative cost change is below this
  double replan_period = 0.05;  // s (the paper: 0.2)
  double rho = 1000.0;          // 1/s², sharpness of the waypoint's Gaussian time window
  // Fraction of the hoop's in-plane velocity (its fall) the quad matches at the crossing; less
  // of it for a crossing the quad climbs to (core/flight/pass_speed.hpp matched_share).
  double hoop_velocity_match = 0.6;
  // The quad's velocity along the hoop's normal the waypoint asks for at the crossing: a share
  // of the speed a steady acceleration would arrive with, within [pass_speed, pass_speed_max]
  // (core/flight/pass_speed.hpp); a share of 0 asks pass_speed of every crossing (the paper).
  double pass_speed = 1.5;        // m/s
  double pass_speed_share = 0.7;  // of the steady arrival speed
  // 4 m/s: the combined-factor scenarios' best (docs/performance.md "Combined factors"). A
  // crossing this fast is braked past the hoop with the loop's braking tilt
  // (control::Reference::kBrakingTilt); without it a trial flown on mocap 50 ms late crossed at
  // 4-5 m/s and its landing left the geofence (tests/faults/trial_faults_test.cpp), and the
  // most had to be 2 m/s.
  double pass_speed_max = 4.0;  // m/s
  // Virtual time: a plan requested at t is flown from the first control tick at or after
  // t + this (hoopsim trials --measured-delay uses each solve's measured time instead).
  double compute_delay = 0.003;  // s
  // What the reachable crossing time counts on before a new plan moves the quad: the radio,
  // the attitude loop and the motors' lag (core/flight/crossing_time.hpp).
  double reach_delay = 0.08;  // s
  // The model's discretization in the planner: one evaluation per step, or RK4's four.
  slq::Integrator integrator = slq::Integrator::kConstantAcceleration;
  // The crossing a plan aims at: the passage, or the reachable time nearest it.
  flight::CrossingRule crossing = flight::CrossingRule::kReachable;
  PlannerWeights weights;
  CommitRule commit;
  // The seed's limit, the line search, the regularization (core/slq/slq_settings.hpp).
  slq::SolverKnobs solver{
      .seed_position_error_limit = 1.0,  // m per axis
      .line_search_steps = 10,
      .line_search_factor = 0.5,
      .regularization_min = 1e-8,
      .regularization_growth = 10.0,
      .regularization_max = 1e6,
  };
  int knots() const;  // round(horizon / step)
  bool operator==(const PlannerConfig&) const = default;
};

// The position loop's gains are the controller's own struct, which has no defaults: a
// TrackingConfig{} is unset. Config::tracking starts from these.
using AltitudeGains = control::AltitudeGains;
using LateralGains = control::LateralGains;
using TrackingConfig = control::TrackingGains;
inline constexpr TrackingConfig kTrackingDefaults{
    .altitude = {.kp = 0.4, .ki = 0.1, .kd = 0.2, .i_limit = 0.05},  // N/m, N/(m s), N s/m, N
    .lateral = {.kp = 0.35, .kd = 0.2},                              // rad/m, rad s/m
    .yaw_kp = 2.0,                                                   // 1/s
    .lookahead = 0.0,                                                // s
    .feedforward_lookahead = 0.03,                                   // s
    // Beyond 44.4° the 0.4395 N of linear_0.120 no longer holds the hover, and the loop's
    // height-first rule (position_controller.cpp) takes the tilt back whenever height is
    // wanted: the rest is for a plan that dives (docs/configuration.md "Thrust and tilt
    // limits": 52° against 44° took far_start.yaml from 77.5 to 93.5 % clean, 56° with the
    // floor guard's 0.65 and 0.3 s against 52° from 94.3 to 95.4 % and descent.yaml from 97.5
    // to 98.5 %, 1000 trials).
    .max_tilt_deg = 56.0,  // deg
};

struct Geofence {
  Vec3 min{0, 0, 0};
  Vec3 max{0, 0, 0};
  bool operator==(const Geofence&) const = default;
};

struct TrialConfig {
  double hoop_radius = 0.44;  // m
  // m, the radius of the hoop's tube: a real trial's crossing is scored for contact against it
  double hoop_tube_radius = 0.01;
  double start_threshold = 1.5;  // m; replanning starts once the rising hoop passes this
  double passage_height = 2.0;   // m; the crossing, on the hoop's way down
  double throw_timeout = 30.0;   // s waiting for a throw before hovering again
  Vec3 start{0, 0, 0};           // required: hover point while waiting for the throw
  Vec3 goal{0, 0, 0};            // required: hover point after the pass
  Geofence geofence;             // required
  bool operator==(const TrialConfig&) const = default;
};

struct TransportConfig {
  std::string mocap;               // required URI (core/uri/endpoint.hpp)
  std::string link;                // required URI
  std::string quad_body = "cf1";   // mocap rigid-body name, or its numeric id
  std::string hoop_body = "hoop";  // mocap rigid-body name, or its numeric id
  // "group.name" of a u8 parameter on the vehicle that is set to 1 when a trigger is accepted
  // (hoopsim serve's thrower is hoopsim.throw); "" = none (a person throws).
  std::string trigger_param;
  // The quad's mocap pose streamed to the vehicle's Kalman filter as external pose: 0 = every
  // mocap frame, else at most this rate, which must be at least 50 Hz
  // (core/flight/pose_stream.hpp).
  double pose_rate_hz = 0.0;
  // A pose captured longer ago than this when it could go out is not sent: the vehicle's
  // filter would fuse it as if it were new (core/flight/pose_stream.hpp).
  double pose_max_age = 0.1;  // s
  // false: no pose is streamed and the estimator is left as the vehicle has it (a positioning
  // deck of its own; or flying as the paper did, on the complementary filter).
  bool stream_pose = true;
  bool operator==(const TransportConfig&) const = default;
};

// What a fault in flight does: land in place, or stop the motors (the state machine's type).
using FailsafeAction = trial::FailsafeAction;

struct BatteryLimits {
  double arm_min = 3.8;  // V; arming refused below
  double land = 3.4;     // V; in flight, the failsafe action is taken below
  bool operator==(const BatteryLimits&) const = default;
};

struct FailsafeConfig {
  double mocap_stale = 0.25;    // s: the quad's position older than this is not flown on
  double link_loss = 0.25;      // s without an ack from the vehicle
  double takeoff_timeout = 10;  // s after the climb (at 0.6 m/s) reached the hover point, unsettled
  double landing_timeout = 5;   // s after the landing's descent reached the floor, not landed
  // s a (re)started hoopd sends nothing while it learns whether the vehicle stands or flies
  // (core/flight/startup.hpp): with the unit's 100 ms restart, inside the 500 ms level-out
  double startup_hold = 0.3;
  BatteryLimits battery;
  FailsafeAction action = FailsafeAction::kLand;
  bool operator==(const FailsafeConfig&) const = default;
};

struct TaskSchedule {
  int priority = 0;  // SCHED_FIFO 1..99; 0 runs the task under the normal scheduler
  int cpu = -1;      // CPU to pin to; -1 leaves it free
  bool operator==(const TaskSchedule&) const = default;
};

struct SchedulerConfig {
  double control_rate_hz = 100.0;
  // Tick the control loop on each mocap frame as it arrives (the control period is then the
  // longest wait, when frames stop); false: on the control period's timer only.
  bool tick_on_mocap = true;
  bool require_realtime = false;  // refuse to start without SCHED_FIFO and mlockall rights
  bool lock_memory = true;        // mlockall when permitted
  TaskSchedule ingest{70, -1};
  TaskSchedule planner{60, -1};
  TaskSchedule control{80, -1};
  TaskSchedule radio{75, -1};
  bool operator==(const SchedulerConfig&) const = default;
};

enum class LogLevel { kTrace, kDebug, kInfo, kWarn, kError };

struct LoggingConfig {
  LogLevel level = LogLevel::kInfo;
  std::string directory = "logs";    // trial CSVs; relative to the working directory; "" = off
  double telemetry_rate_hz = 100.0;  // Hz: at the control rate every tick is a flight-log row
  bool operator==(const LoggingConfig&) const = default;
};

// The control socket that hoopctl talks to (daemon/control). `hoopd --socket PATH` overrides the
// path, so tests and a second daemon need no root.
struct ControlConfig {
  std::string socket = "/run/hoopd/control.sock";
  std::string group = "hoop";  // may connect, with root and the daemon's own user
  int max_clients = 8;
  bool operator==(const ControlConfig&) const = default;
};

// The in-process simulated world that sim:// transports fly against.
struct SimConfig {
  std::string scenario;      // scenario file; "" = the built-in scenarios/paper.yaml
  int seed = 1;              // the world's random draws (throw, latencies, noise)
  double throw_delay = 0.5;  // s from an accepted trigger to the simulated throw
  bool operator==(const SimConfig&) const = default;
};

// DDS telemetry out (io/dds/README.md): poses, the plan, the state and trial results on ROS 2
// topics under rt/hoopd/<vehicle.name>/.
struct TelemetryConfig {
  bool dds = false;           // publish
  int domain = 0;             // DDS domain (ROS_DOMAIN_ID)
  double pose_rate_hz = 100;  // pose topics (and state changes are published as they happen)
  bool operator==(const TelemetryConfig&) const = default;
};

struct Config {
  VehicleConfig vehicle;
  EstimationConfig estimation;
  PlannerConfig planner;
  TrackingConfig tracking = kTrackingDefaults;
  TrialConfig trial;
  TransportConfig transports;
  FailsafeConfig failsafes;
  SchedulerConfig scheduler;
  LoggingConfig logging;
  ControlConfig control;
  SimConfig sim;
  TelemetryConfig telemetry;
  bool operator==(const Config&) const = default;
};

}  // namespace hoop::config
