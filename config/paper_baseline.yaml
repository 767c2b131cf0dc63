# The paper's own schedule on the simulated world, for comparison rows (hoopsim trials
# --config config/paper_baseline.yaml): one SLQ iteration per replan, a replan every 200 ms,
# commit after 4; a 30 degree tilt limit and one 30 ms look-ahead for position and
# feed-forward alike; a level pass and the waypoint velocity weight of the first rows; the
# plans aim at the passage itself.
# Everything not listed is config/sim.yaml's default.
planner:
  replan_period: 0.2              # s between replans
  iterations: 1                   # SLQ iterations per replan
  hoop_velocity_match: 0          # the paper flies level through the hoop
  pass_speed_share: 0             # one pass speed for every crossing
  crossing: passage               # the paper's waypoint: the hoop at the passage height
  weights:
    W_p:
      velocity: [50, 50, 50]      # the weight the comparison rows were first measured with
  commit:
    after_replans: 4              # stop replanning after this many
    window: 0.25                  # s, or once the crossing is closer than this
tracking:
  lookahead: 0.03                 # s ahead for the tracked position and velocity
  feedforward_lookahead: 0.03     # s ahead for the feed-forward attitude and thrust
  max_tilt_deg: 30                # deg, roll and pitch command limit
trial:
  start: [-1, 0, 2]               # m, hover point while waiting for the throw
  goal: [1, 0, 2]                 # m, hover point after the pass
  geofence: {min: [-3, -3, 0], max: [3, 3, 3.5]}  # m
transports:
  mocap: "sim://"                 # the built-in simulated world
  link: "sim://"
