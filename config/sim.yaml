# hoopd configuration for the built-in simulated world: the embedded default, used when hoopd
# is started without --config. Every key is listed here with its default; a config of your own
# need only say what differs. Units are SI (m, s, N, rad) unless the key says otherwise
# (_deg, _hz). The world frame is Z-up, gravity along -z.
# Required keys (no default): transports.mocap, transports.link, trial.start, trial.goal,
# trial.geofence.

vehicle:
  name: "cf1"                     # vehicle name: namespaces DDS topics and logs; [A-Za-z0-9_-]
  mass: 0.032                     # kg, including the mocap markers
  inertia: [1.657e-05, 1.666e-05, 2.926e-05]   # principal moments Ixx Iyy Izz, kg m^2
  drag: [0.0075, 0.0075, 0.0085]  # translational drag A (world frame), N s/m
  gravity: 9.81                   # m/s^2
  thrust_max: 0.43                # N, collective thrust the planner may use
  thrust_min: 0.15                # N, least collective thrust planned and commanded in a trial
                                  # (under the firmware's cut the motors, and its attitude loop,
                                  # stop); below the hover thrust
  torque_max: [0.01, 0.01, 0.002] # N m, planner's limits on |tau_phi|, |tau_theta|, |tau_psi|
  radius: 0.065                   # m, collision radius including propellers
  power_path: linear_0.120        # what a thrust command means on the firmware: raw_duty (up to 2015.1),
                                  # battery_scaled (2015.08-2025.02), linear_0.1125 (2025.09,
                                  # 2025.12), linear_0.120 (2026.04 and later)
  rotor:
    thrust_coefficients: [2.130295e-11, 1.032633e-06, 0.00054845600]  # N per motor = a p^2 + b p + c, p in [0, 65535]
    yaw_torque_per_thrust: 0.006  # m, yaw torque per newton of motor thrust
    time_constant: 0.0625         # s, first-order motor lag (identified: 62-65 ms)
    arm_length: 0.046             # m, motor to centre

estimation:
  cutoff_hz: 10                   # Hz, low-pass cutoff of the velocity observers
  max_gap: 0.1                    # s; a longer gap between mocap frames resets an observer
  horizontal_velocity_factor: 1   # scales the hoop's observed horizontal velocity in prediction
  learn_thrust_scale: true        # learn the thrust scale in hover before the throw (a mass or
                                  # battery error is then no altitude error in the dash)

planner:
  horizon: 3                      # s, SLQ-MPC horizon
  step: 0.01                      # s, knot spacing (horizon / step knots, at most 1000)
  iterations: 1                   # SLQ iterations per replan (the paper used 1)
  tolerance: 0.0001               # stop iterating when the relative cost change falls below this
  replan_period: 0.05             # s between replans (the paper: 0.2)
  rho: 1000                       # 1/s^2, sharpness of the waypoint's Gaussian time window
  hoop_velocity_match: 0.6        # 0..1, share of the hoop's in-plane velocity (its fall) the quad
                                  # matches at the crossing: timing errors then miss by less
                                  # (less of it for a crossing the quad climbs to)
  pass_speed: 1.5                 # m/s, 0..10, the least velocity along the hoop's normal the
                                  # waypoint asks for at the crossing
  pass_speed_share: 0.7           # 0..1.5, the speed asked is this share of the one a steady
                                  # acceleration to the crossing arrives with (0: pass_speed always)
  pass_speed_max: 4               # m/s, 0..10, the most it asks
  compute_delay: 0.003            # s; simulation only: a replan is flown this long after it
                                  # was asked for (hoopsim trials --measured-delay: its solve time)
  reach_delay: 0.08               # s, 0..0.5, before a new plan moves the quad (radio, attitude
                                  # loop, motors): what the reachable crossing time counts on
  integrator: constant_acceleration  # model discretization: constant_acceleration (fast) or rk4
  crossing: reachable             # the crossing plans aim at: passage (the hoop at trial.passage_height,
                                  # as the paper) or reachable (the time nearest it the quad can make)
  weights:                        # diagonal cost weights; initial values, tuned by the planner work
    Q:                            # running state cost, about the goal
      position: [0.5, 0.5, 0.5]   # x y z
      attitude: [0.1, 0.1, 0.1]   # roll pitch yaw
      velocity: [0.2, 0.2, 0.2]   # vx vy vz
      rates: [0.01, 0.01, 0.01]   # Euler rates
    R:                            # input cost, about hover
      thrust: 10                  # per N^2
      torque: [20000, 20000, 20000]  # per (N m)^2
    H:                            # terminal state cost, about the goal
      position: [200, 200, 200]   # x y z
      attitude: [10, 10, 10]      # roll pitch yaw
      velocity: [50, 50, 50]      # vx vy vz
      rates: [1, 1, 1]            # Euler rates
    W_p:                          # waypoint cost, about the predicted hoop state
      position: [2000, 2000, 2000]  # x y z
      attitude: [0, 0, 0]         # roll pitch yaw
      velocity: [5, 5, 5]         # desired velocity along the hoop normal
      rates: [0, 0, 0]            # Euler rates
  commit:                         # when to stop replanning and fly the last plan
    after_replans: 20             # after this many replans (the paper: 3 to 4)
    window: 0.05                  # s, or once the crossing is closer than this
  solver:                         # the SLQ solver's own knobs (core/slq/slq_settings.hpp)
    seed_position_error_limit: 1  # m per axis the cold seed's LQR sees of the position error
    line_search_steps: 10         # line-search tries: alpha = 1, then times the factor
    line_search_factor: 0.5       # 0.01..0.99
    regularization_min: 1e-08     # the backward pass's regularization (a fraction of the input
    regularization_growth: 10     # Hessian's largest diagonal entry): from min, times growth
    regularization_max: 1000000   # after each failure; past max the solve stops

tracking:                         # the 100 Hz position loop
  altitude:                       # PID on height, output in N of thrust
    kp: 0.4                       # N/m
    ki: 0.1                       # N/(m s)
    kd: 0.2                       # N s/m
    i_limit: 0.05                 # N, integrator clamp
  lateral:                        # PD on horizontal error in the yaw frame, output in rad of tilt
    kp: 0.35                      # rad/m
    kd: 0.2                       # rad s/m
  yaw_kp: 2                       # 1/s, yaw-rate command per rad of yaw error
  lookahead: 0                    # s ahead in the trajectory for the position and velocity tracked
  feedforward_lookahead: 0.03     # s ahead for the feed-forward attitude and thrust (attitude lag)
  max_tilt_deg: 56                # deg, roll and pitch command limit

trial:
  hoop_radius: 0.44               # m, radius of the hoop's centre line
  hoop_tube_radius: 0.01          # m, radius of the hoop's tube: a real trial's crossing is
                                  # scored for contact against it
  start_threshold: 1.5            # m; the quad reacts once the rising hoop passes this height
  passage_height: 2               # m, target crossing height on the hoop's way down
  throw_timeout: 30               # s waiting for a throw before hovering again
  start: [-1, 0, 2]               # m, hover point while waiting for the throw (required)
  goal: [1, 0, 2]                 # m, hover point after the pass (required)
  geofence:                       # box the quad must stay in (required)
    min: [-3, -3, 0]              # m
    max: [3, 3, 3.5]              # m

transports:
  mocap: "sim://"                 # motion capture: sim://, natnet://..., dds://... (required)
  link: "sim://"                  # vehicle link: sim://, radio://..., udp://..., can://... (required)
  quad_body: "cf1"                # mocap rigid-body name (or numeric id) of the quad
  hoop_body: "hoop"               # mocap rigid-body name (or numeric id) of the hoop
  trigger_param: ""               # "group.name" of a u8 vehicle param set to 1 on an accepted
                                  # trigger (hoopsim serve: "hoopsim.throw"); "" = a person throws
  pose_rate_hz: 0                 # Hz the quad's mocap pose goes to the vehicle's Kalman filter
                                  # (external pose); 0 = every mocap frame, else at least 50
  pose_max_age: 0.1               # s, a pose older than this when it could go out is not sent
  stream_pose: true               # false: no pose streamed and the estimator left as the vehicle
                                  # has it (a positioning deck; the paper's complementary filter)

failsafes:
  mocap_stale: 0.25               # s: older quad positions are not flown on (docs/failsafes.md)
  link_loss: 0.25                 # s without an ack from the vehicle
  takeoff_timeout: 10             # s after the take-off's climb reached the hover point, still
                                  # not settled there: a fault
  landing_timeout: 5              # s, 1..60, after the landing's descent reached the floor,
                                  # still not landed (on a box, held): the motors are stopped
  startup_hold: 0.3               # s, 0.05..0.35: a started hoopd sends nothing while it learns
                                  # whether the vehicle stands or flies (docs/failsafes.md)
  battery:
    arm_min: 3.8                  # V; arming is refused below this
    land: 3.4                     # V; in flight, the failsafe action is taken below this
  action: land                    # land (in place) or stop (motors off at once)

scheduler:
  control_rate_hz: 100            # Hz, tracking loop and setpoint rate (the slowest, with
                                  # tick_on_mocap: then it is the wait when frames stop)
  tick_on_mocap: true             # tick on each mocap frame as it arrives (a fresh frame
                                  # reaches the link within a millisecond); false: timer only
  require_realtime: false         # true: refuse to start without SCHED_FIFO and mlockall rights
  lock_memory: true               # mlockall when permitted
  ingest:                         # mocap ingest (and the world under sim://)
    priority: 70                  # SCHED_FIFO 1..99; 0 = normal scheduling
    cpu: -1                       # CPU to pin to; -1 = any
  planner:                        # SLQ-MPC replanning
    priority: 60                  # SCHED_FIFO 1..99; 0 = normal scheduling
    cpu: -1                       # CPU to pin to; -1 = any
  control:                        # 100 Hz tracking loop and trial state machine
    priority: 80                  # SCHED_FIFO 1..99; 0 = normal scheduling
    cpu: -1                       # CPU to pin to; -1 = any
  radio:                          # link I/O
    priority: 75                  # SCHED_FIFO 1..99; 0 = normal scheduling
    cpu: -1                       # CPU to pin to; -1 = any

logging:
  level: info                     # trace, debug, info, warn or error
  directory: "logs"               # trial CSVs, relative to the working directory; "" = none
  telemetry_rate_hz: 100          # Hz, rows per second in the flight log (0: none); at the
                                  # control rate, as here, every tick is a row

control:                          # the socket hoopctl talks to (hoopd --socket PATH overrides it)
  socket: "/run/hoopd/control.sock"  # its directory is created with mode 0770
  group: "hoop"                   # members may connect (and root, and hoopd's own user)
  max_clients: 8                  # connections at once; more are refused

sim:                              # the in-process world that sim:// transports fly against
  scenario: ""                    # scenario file (scenarios/README.md); "" = built in (scenarios/paper.yaml)
  seed: 1                         # the world's random draws: throw, latencies, noise
  throw_delay: 0.5                # s from an accepted trigger to the simulated throw

telemetry:                        # DDS out, ROS 2 names: rt/hoopd/<vehicle.name>/... (io/dds/README.md)
  dds: false                       # publish poses, the plan, the state and trial results
  domain: 0                       # DDS domain (ROS_DOMAIN_ID)
  pose_rate_hz: 100               # Hz, the pose topics
