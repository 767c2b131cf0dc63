# Unit tests mirror the source tree: one GoogleTest executable per layer keeps the build lean.
if(HOOP_BUILD_TESTS)
  find_package(GTest REQUIRED)
  include(GoogleTest)

  # hoop_test(NAME SOURCES... [LABELS L...]). The label `scenario` marks the tests that read
  # the repository's scenarios/ (tools/dev standalone runs them in a bare clone).
  function(hoop_test name)
    cmake_parse_arguments(ARG "" "" "LABELS" ${ARGN})
    add_executable(${name} ${ARG_UNPARSED_ARGUMENTS})
    target_link_libraries(${name} PRIVATE GTest::gtest_main GTest::gmock)
    target_compile_definitions(${name} PRIVATE HOOP_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
    if(ARG_LABELS)
      gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES LABELS "${ARG_LABELS}")
    else()
      gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60)
    endif()
  endfunction()

  hoop_test(hoop_core_tests
    core/control/floor_guard_test.cpp
    core/control/position_controller_test.cpp
    core/estimation/hoop_predictor_test.cpp
    core/estimation/motion_window_test.cpp
    core/estimation/outlier_gate_test.cpp
    core/estimation/thrust_scale_test.cpp
    core/flight/crossing_time_test.cpp
    core/flight/dead_reckoning_test.cpp
    core/flight/pass_speed_test.cpp
    core/flight/pose_stream_test.cpp
    core/flight/arming_checks_test.cpp
    core/flight/trial_commander_test.cpp
    core/flight/startup_test.cpp
    core/flight/reference_generator_test.cpp
    core/flight/replan_schedule_test.cpp
    core/flight/failsafe_test.cpp
    core/flight/mocap_estimator_test.cpp
    core/flight/flight_pipeline_test.cpp
    core/flight/flight_software_test.cpp
    core/estimation/velocity_observer_test.cpp
    core/math/euler_zyx_test.cpp
    core/model/quad_model_test.cpp
    core/sim/crazyflie_plant_test.cpp
    core/sim/battery_test.cpp
    core/sim/fault_injection_test.cpp
    core/firmware/attitude_test.cpp
    core/firmware/commander_test.cpp
    core/firmware/power_distribution_test.cpp
    core/scoring/forecast_scorer_test.cpp
    core/scoring/mocap_trial_scorer_test.cpp
    core/scoring/trial_follower_test.cpp
    core/sim/distribution_test.cpp
    core/sim/hoop_and_scoring_test.cpp
    core/sim/vehicle_truth_test.cpp
    core/slq/lqr_test.cpp
    core/slq/quadratic_costs_test.cpp
    core/slq/slq_solver_test.cpp
    core/trial/state_machine_test.cpp
    core/uri/endpoint_test.cpp
  )
  # The settings the tests fly come from the config (tests/shipped_settings.hpp).
  target_link_libraries(hoop_core_tests PRIVATE hoop_core hoop_config)

  # Replaces the global operator new: its own executable, so other tests keep the real one.
  hoop_test(hoop_allocation_tests
    counting_allocator.cpp
    core/flight/pipeline_allocation_test.cpp
    core/slq/solver_allocation_test.cpp
    daemon/realtime_allocation_test.cpp
  )
  target_link_libraries(hoop_allocation_tests PRIVATE hoop_core hoop_daemon)

  hoop_test(hoop_config_tests
    config/broken_configs_test.cpp
    config/loader_test.cpp
    config/planner_settings_test.cpp
    config/scenario_loader_test.cpp
    config/site_test.cpp
    config/text_util_test.cpp
    LABELS scenario
  )
  target_link_libraries(hoop_config_tests PRIVATE hoop_config)

  # Whole simulated trials with the shipped config and the public scenario (scenarios/).
  hoop_test(hoop_integration_tests
    integration/closed_loop_test.cpp
    integration/failsafe_trials_test.cpp
    integration/noisy_mocap_test.cpp
    integration/trials_test.cpp
    LABELS scenario
  )
  target_link_libraries(hoop_integration_tests PRIVATE hoop_daemon)

  # hoopd and hoopctl as processes, through whole simulated trials in real time.
  hoop_test(hoop_daemon_process_tests
    integration/daemon_process_test.cpp
  )
  target_link_libraries(hoop_daemon_process_tests PRIVATE hoop_control hoop_io hoop_tools_report)
  target_compile_definitions(hoop_daemon_process_tests PRIVATE HOOPD="$<TARGET_FILE:hoopd>"
                                                               HOOPCTL="$<TARGET_FILE:hoopctl>"
                                                               HOOPSIM="$<TARGET_FILE:hoopsim>")
  add_dependencies(hoop_daemon_process_tests hoopd hoopctl hoopsim)

  # hoopd's real transports against hoopsim serve (NatNet, CRTP over UDP, DDS) as processes.
  hoop_test(hoop_transport_process_tests
    integration/transports_process_test.cpp
    io/dds/dds_test_support.cpp
  )
  target_link_libraries(hoop_transport_process_tests PRIVATE hoop_control hoop_io)
  target_compile_definitions(hoop_transport_process_tests PRIVATE HOOPD="$<TARGET_FILE:hoopd>"
                             HOOPCTL="$<TARGET_FILE:hoopctl>" HOOPSIM="$<TARGET_FILE:hoopsim>")
  add_dependencies(hoop_transport_process_tests hoopd hoopctl hoopsim)

  hoop_test(hoop_tools_tests
    tools/plot/axes_test.cpp
    tools/plot/cairo_canvas_test.cpp
    tools/plot/figure_files_test.cpp
    tools/plot/figure_test.cpp
    tools/plot/figures_test.cpp
    tools/plot/raster.cpp
    tools/plot/text_test.cpp
    tools/flight_replay_test.cpp
    tools/sweep_test.cpp
    tools/trial_report_test.cpp
    LABELS scenario
  )
  target_link_libraries(hoop_tools_tests PRIVATE hoop_tools_report hoop_tools_plot hoop_daemon)

  # hoopsim serve: its pure parts, and the process over NatNet and CRTP on UDP.
  hoop_test(hoop_tools_serve_tests
    io/dds/dds_test_support.cpp
    tools/hoopsim_serve_test.cpp
    tools/serve/dds_serve_test.cpp
    tools/serve/natnet_serve_test.cpp
    tools/serve/serve_models_test.cpp
    LABELS scenario
  )
  target_link_libraries(hoop_tools_serve_tests PRIVATE hoop_tools_serve)
  target_compile_definitions(hoop_tools_serve_tests PRIVATE HOOPSIM="$<TARGET_FILE:hoopsim>")
  add_dependencies(hoop_tools_serve_tests hoopsim)

  hoop_test(hoop_daemon_tests
    daemon/config_commands_test.cpp
    daemon/flight_runtime_test.cpp
    daemon/log_writer_test.cpp
    daemon/flight_log_columns_test.cpp
    daemon/flight_log_reader_test.cpp
    daemon/status_keys_test.cpp
    daemon/flight_tasks_test.cpp
    daemon/firmware_check_test.cpp
    daemon/virtual_scheduler_test.cpp
    daemon/sim_world_task_test.cpp
  )
  target_link_libraries(hoop_daemon_tests PRIVATE hoop_daemon)
  # The runtime's own threads: the tsan preset runs these under ThreadSanitizer.
  hoop_test(hoop_daemon_thread_tests daemon/flight_runtime_threads_test.cpp LABELS concurrency)
  target_link_libraries(hoop_daemon_thread_tests PRIVATE hoop_daemon)

  add_subdirectory(daemon/rt)
  add_subdirectory(daemon/control)
  add_subdirectory(daemon/service)
  add_subdirectory(io)
  add_subdirectory(timing)
  add_subdirectory(faults)

  add_test(NAME layering COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/layering_check.sh ${PROJECT_SOURCE_DIR})
  add_test(NAME layering.finds_what_is_wrong
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/layering_check_test.sh
                   ${CMAKE_CURRENT_SOURCE_DIR}/layering_check.sh)

  # The shipped executable, end to end: exit codes and output of the documented flags.
  add_test(NAME hoopd.check_config_sim COMMAND hoopd --check-config ${PROJECT_SOURCE_DIR}/config/sim.yaml)
  set_tests_properties(hoopd.check_config_sim PROPERTIES PASS_REGULAR_EXPRESSION "valid")
  add_test(NAME hoopd.check_config_hoopsim COMMAND hoopd --check-config ${PROJECT_SOURCE_DIR}/config/hoopsim.yaml)
  set_tests_properties(hoopd.check_config_hoopsim PROPERTIES PASS_REGULAR_EXPRESSION "udp://127.0.0.1:19850")
  add_test(NAME hoopd.check_config_hardware COMMAND hoopd --check-config ${PROJECT_SOURCE_DIR}/config/hoopd.yaml)
  set_tests_properties(hoopd.check_config_hardware PROPERTIES PASS_REGULAR_EXPRESSION "radio://0/80/2M/E7E7E7E7E7")
  add_test(NAME hoopd.check_config_missing_file COMMAND hoopd --check-config /nonexistent/hoopd.yaml)
  set_tests_properties(hoopd.check_config_missing_file PROPERTIES WILL_FAIL TRUE)
  add_test(NAME hoopd.version COMMAND hoopd --version)
  set_tests_properties(hoopd.version PROPERTIES PASS_REGULAR_EXPRESSION "hoopd ${PROJECT_VERSION}")
  add_test(NAME hoopsim.trials COMMAND hoopsim trials --scenario
           ${PROJECT_SOURCE_DIR}/scenarios/paper.yaml --count 4 --jobs 2)
  set_tests_properties(hoopsim.trials PROPERTIES PASS_REGULAR_EXPRESSION "4 trials, seed 1"
                                                 LABELS scenario)
  add_test(NAME hoopsim.trials_dry COMMAND hoopsim trials --scenario
           ${PROJECT_SOURCE_DIR}/scenarios/paper.yaml --count 4 --jobs 2 --dry)
  set_tests_properties(hoopsim.trials_dry PROPERTIES
                       PASS_REGULAR_EXPRESSION "dry runs: every replan's forecast.*\n +1 +4 "
                       LABELS scenario)
  add_test(NAME hoopsim.bad_scenario COMMAND hoopsim trials --scenario
           ${PROJECT_SOURCE_DIR}/config/sim.yaml --count 1)
  set_tests_properties(hoopsim.bad_scenario PROPERTIES
                       PASS_REGULAR_EXPRESSION "missing required key 'quad'")
  foreach(case writes svg bad-format bad-trial unwritable)
    add_test(NAME hoopsim.plots_${case}
             COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/tools/hoopsim_plots_test.sh ${case}
                     $<TARGET_FILE:hoopsim> ${PROJECT_SOURCE_DIR}/scenarios/paper.yaml
                     ${CMAKE_CURRENT_BINARY_DIR}/hoopsim_plots/${case})
    set_tests_properties(hoopsim.plots_${case} PROPERTIES LABELS scenario)
  endforeach()
  set_tests_properties(hoopsim.plots_svg PROPERTIES ENVIRONMENT
                       "LSAN_OPTIONS=suppressions=${CMAKE_CURRENT_SOURCE_DIR}/lsan_cairo_svg.supp")
  foreach(case runs bad-spec bad-value)
    add_test(NAME hoopsim.sweep_${case}
             COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/tools/hoopsim_sweep_test.sh ${case}
                     $<TARGET_FILE:hoopsim> ${PROJECT_SOURCE_DIR}/scenarios/paper.yaml
                     ${CMAKE_CURRENT_BINARY_DIR}/hoopsim_sweep/${case})
    set_tests_properties(hoopsim.sweep_${case} PROPERTIES LABELS scenario)
  endforeach()
  add_test(NAME hoopsim.help_plots COMMAND hoopsim trials --help)
  set_tests_properties(hoopsim.help_plots PROPERTIES
                       PASS_REGULAR_EXPRESSION "--plots DIR.*fig10_replans.png.*--plot-trial K")
  add_test(NAME hoopsim.help_plot_format COMMAND hoopsim trials --help)
  set_tests_properties(hoopsim.help_plot_format PROPERTIES
                       PASS_REGULAR_EXPRESSION "--plot-format FORMAT:{png,svg}.*svg \\(vector")
  add_test(NAME hoopd.help COMMAND hoopd --help)
  set_tests_properties(hoopd.help PROPERTIES PASS_REGULAR_EXPRESSION "--check-config")
endif()

if(HOOP_BUILD_BENCH)
  add_subdirectory(bench)
endif()
