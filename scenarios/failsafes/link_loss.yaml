# The link to the vehicle is cut 0.3 s after the release, mid-dash, for good: no setpoint
# reaches the vehicle, whose own watchdogs level it after 0.5 s and stop its motors after 2 s;
# hoopd's link-lost failsafe lands, but nothing it sends arrives. Expected: it falls.
# The rest is scenarios/paper.yaml. The format: scenarios/README.md ("fault").
name: link_loss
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
fault:
  kind: link_loss
  at_s: 0.3
