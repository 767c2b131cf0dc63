# hoop_core: pure computation. Links Eigen and nothing of ours.
add_library(hoop_core STATIC
  control/legacy_setpoint.cpp
  control/position_controller.cpp
  estimation/hoop_predictor.cpp
  flight/blind_descent.cpp
  flight/flight_pipeline.cpp
  flight/replanner.cpp
  estimation/outlier_gate.cpp
  estimation/velocity_observer.cpp
  math/euler_zyx.cpp
  model/quad_model.cpp
  model/quad_params.cpp
  model/thrust_map.cpp
  firmware/release.cpp
  sim/crazyflie_plant.cpp
  scoring/forecast_scorer.cpp
  scoring/mocap_trial_scorer.cpp
  sim/crossing_scorer.cpp
  sim/distribution.cpp
  sim/hoop.cpp
  sim/sim_world.cpp
  sim/vehicle_truth.cpp
  slq/lqr.cpp
  slq/quadratic_costs.cpp
  slq/slq_solver.cpp
  slq/waypoint.cpp
  trial/state_machine.cpp
  uri/endpoint.cpp
)
target_link_libraries(hoop_core PUBLIC Eigen3::Eigen hoop_options)
