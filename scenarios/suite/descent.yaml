# The quad waits high, at 2.4 m, and descends 0.8 m to a 1.6 m passage. The hand is at 1.0 m,
# the start threshold is 0.4 m below the passage, tracking degrades 0.2 m above it and the apex
# is 0.2 to 0.8 m above it. Everything else is scenarios/paper.yaml's. Part of the robustness
# suite (scenarios/suite/README.md); the format: scenarios/README.md.
name: descent
quad:
  start: [-1.0, 0.0, 2.4]
  goal: [1.0, 0.0, 1.6]
  radius: 0.065
hoop:
  radius: 0.44
  tube_radius: 0.01
  release:
    position: [{mean: 0.0, std: 0.08}, {mean: 0.0, std: 0.15}, {mean: 1.0, std: 0.08}]
    apex_height: {mean: 2.10, std: 0.12, min: 1.80, max: 2.40}
    velocity_in_plane: {mean: 0.0, std: 0.25}
    velocity_normal: {mean: 0.0, std: 0.12}
    yaw_deg: {mean: 0.0, std: 4.0}
    spin_deg_s: [{mean: 0.0, std: 10.0}, {mean: 0.0, std: 10.0}, {mean: 0.0, std: 20.0}]
task:
  start_threshold: 1.2
  passage_height: 1.6
mocap:
  rate_hz: 120
  latency_s: {min: 0.004, max: 0.008}
  position_noise: 0.0005
  attitude_noise_deg: 0.2
  dropout_probability: 0.01
  degraded_above: 1.8
  degraded_dropout_probability: 0.3
radio:
  latency_s: {min: 0.003, max: 0.008}
  loss_probability: 0.02
