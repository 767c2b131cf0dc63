# A climb of 0.5 m from 1.5 m away to a 0.35 m hoop, with everything else varied at once.
# Every factor that is a distribution in the format is drawn per trial across its range in the
# suite (scenarios/suite/README.md, "mixed"); the geometry is fixed per file. Part of the
# robustness suite; the format: scenarios/README.md.
name: mixed_climb
quad:
  start: [-1.5, 0.0, 1.5]
  goal: [1.0, 0.0, 2.0]
  radius: 0.065
hoop:
  radius: 0.35
  tube_radius: 0.01
  release:
    position: [{mean: 0.0, std: 0.08}, {min: -0.4, max: 0.4}, {mean: 1.1, std: 0.1}]
    apex_height: {min: 2.3, max: 2.9}
    velocity_in_plane: {min: -0.5, max: 0.5}
    velocity_normal: {min: -0.5, max: 0.5}
    yaw_deg: {min: -20.0, max: 20.0}
    spin_deg_s: [{mean: 0.0, std: 10.0}, {mean: 0.0, std: 10.0}, {mean: 0.0, std: 20.0}]
task:
  start_threshold: 1.5
  passage_height: 2.0
mocap:
  rate_hz: 120
  latency_s: {min: 0.002, max: 0.020}
  position_noise: {min: 0.0, max: 0.003}
  attitude_noise_deg: {min: 0.0, max: 1.0}
  dropout_probability: 0.01
  degraded_above: 2.2
  degraded_dropout_probability: 0.3
radio:
  latency_s: {min: 0.003, max: 0.008}
  loss_probability: 0.05
vehicle:
  mass_factor: {min: 0.9, max: 1.1}
  thrust_scale: {min: 0.85, max: 1.15}
  motor_lag_s: {min: 0.04, max: 0.09}
  inertia_factor: {min: 0.9, max: 1.1}
  marker_offset: [{min: -0.01, max: 0.01}, {min: -0.01, max: 0.01}, {min: 0.0, max: 0.01}]
  firmware: "2026.08"
  battery_charge: {min: 0.6, max: 1.0}
