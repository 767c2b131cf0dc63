# The true vehicle is not the config's: mass within 10 %, thrust within 15 %, motor lag 40 to 90
# ms, inertia within 10 %, the marker body up to 1 cm off the centre of mass, a battery between
# 60 % and full. Everything else is scenarios/paper.yaml's. Part of the robustness suite
# (scenarios/suite/README.md); the format: scenarios/README.md.
name: vehicle_mismatch
quad:
  start: [-1.0, 0.0, 2.0]
  goal: [1.0, 0.0, 2.0]
  radius: 0.065
hoop:
  radius: 0.44
  tube_radius: 0.01
  release:
    position: [{mean: 0.0, std: 0.08}, {mean: 0.0, std: 0.15}, {mean: 1.1, std: 0.1}]
    apex_height: {mean: 2.5, std: 0.12, min: 2.2, max: 2.8}
    velocity_in_plane: {mean: 0.0, std: 0.25}
    velocity_normal: {mean: 0.0, std: 0.12}
    yaw_deg: {mean: 0.0, std: 4.0}
    spin_deg_s: [{mean: 0.0, std: 10.0}, {mean: 0.0, std: 10.0}, {mean: 0.0, std: 20.0}]
task:
  start_threshold: 1.5
  passage_height: 2.0
mocap:
  rate_hz: 120
  latency_s: {min: 0.004, max: 0.008}
  position_noise: 0.0005
  attitude_noise_deg: 0.2
  dropout_probability: 0.01
  degraded_above: 2.2
  degraded_dropout_probability: 0.3
radio:
  latency_s: {min: 0.003, max: 0.008}
  loss_probability: 0.02
vehicle:
  mass_factor: {min: 0.9, max: 1.1}
  thrust_scale: {min: 0.85, max: 1.15}
  motor_lag_s: {min: 0.04, max: 0.09}
  inertia_factor: {min: 0.9, max: 1.1}
  marker_offset: [{min: -0.01, max: 0.01}, {min: -0.01, max: 0.01}, {min: 0.0, max: 0.01}]
  firmware: "2026.08"
  battery_charge: {min: 0.6, max: 1.0}
