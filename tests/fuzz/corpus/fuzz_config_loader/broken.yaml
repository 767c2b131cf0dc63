vehicle:
  mass: -1
planner: [1, 2
