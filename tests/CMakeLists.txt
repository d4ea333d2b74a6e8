include(GoogleTest)

# Where the tests find robot models: the project's own and, when present, the
# public ones beside the project (../shared/models).
set(HIERARCH_PROJECT_MODELS_DIR ${PROJECT_SOURCE_DIR}/sandbox/models)
get_filename_component(HIERARCH_SHARED_MODELS_DIR ${PROJECT_SOURCE_DIR}/../shared/models ABSOLUTE)

add_library(hierarch_test_support STATIC support/test_models.cpp)
target_include_directories(hierarch_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(hierarch_test_support PUBLIC hierarch GTest::gtest)
target_compile_definitions(hierarch_test_support PUBLIC
  HIERARCH_PROJECT_MODELS_DIR="${HIERARCH_PROJECT_MODELS_DIR}"
  HIERARCH_SHARED_MODELS_DIR="${HIERARCH_SHARED_MODELS_DIR}"
  HIERARCH_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data")

# hierarch_test(name sources... [SANDBOX] [PROPERTIES prop value...]): a gtest
# executable whose tests ctest discovers; PROPERTIES are set on each discovered
# test. SANDBOX: the test uses the Bullet sandbox library (hierarch_sandbox);
# with -DHIERARCH_BUILD_SANDBOX=OFF it is neither built nor registered.
function(hierarch_test name)
  cmake_parse_arguments(HIERARCH_TEST "SANDBOX" "" "PROPERTIES" ${ARGN})
  if(HIERARCH_TEST_SANDBOX AND NOT HIERARCH_BUILD_SANDBOX)
    return()
  endif()
  add_executable(${name} ${HIERARCH_TEST_UNPARSED_ARGUMENTS})
  target_link_libraries(${name} PRIVATE hierarch_test_support GTest::gtest_main hierarch_warnings)
  if(HIERARCH_TEST_SANDBOX)
    target_link_libraries(${name} PRIVATE hierarch_sandbox)
  endif()
  if(HIERARCH_TEST_PROPERTIES)
    gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES ${HIERARCH_TEST_PROPERTIES})
  else()
    gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60)
  endif()
endfunction()

# hierarch_sdk_test(name sources...): a test of the SDK and its plugins alone
# (no Bullet sandbox, no command line). The sanitizer job (.ci/sanitize.sh)
# builds and runs these; the target hierarch_sdk_tests
# builds them all; their ctest label is `sdk`.
add_custom_target(hierarch_sdk_tests)
function(hierarch_sdk_test name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE hierarch_test_support GTest::gtest_main hierarch_warnings)
  target_compile_definitions(${name} PRIVATE HIERARCH_CONFIGS_DIR="${PROJECT_SOURCE_DIR}/sandbox/configs")
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES LABELS sdk)
  add_dependencies(${name} hierarch_plugin_tasks hierarch_plugin_constraints hierarch_plugin_solver_weighted
                   hierarch_plugin_solver_hqp hierarch_plugin_solver_tsid hierarch_plugin_solver_ghc
                   hierarch_plugin_solver_ghc_quasistatic hierarch_plugin_qp_ipopt hierarch_plugin_qp_nlopt)
  add_dependencies(hierarch_sdk_tests ${name})
endfunction()

# Hostile input (issues 12 and 14): the readers, the setters, empty blocks in
# the solvers, and a seeded mutation test of configurations, states and URDFs.
hierarch_sdk_test(config_node_test config/config_node_test.cpp)
hierarch_sdk_test(task_setters_test problem/task_setters_test.cpp)
hierarch_sdk_test(robot_state_reader_test problem/robot_state_reader_test.cpp)
hierarch_sdk_test(max_abs_entry_test solvers/max_abs_entry_test.cpp)
hierarch_sdk_test(row_space_elimination_test solvers/row_space_elimination_test.cpp)
hierarch_sdk_test(full_rank_least_squares_test solvers/full_rank_least_squares_test.cpp)
hierarch_sdk_test(level_point_check_test solvers/level_point_check_test.cpp)
hierarch_sdk_test(ghc_filtered_regularization_test solvers/ghc_filtered_regularization_test.cpp)
hierarch_sdk_test(fixed_base_solvers_test solvers/fixed_base_solvers_test.cpp)
hierarch_sdk_test(reader_mutation_test fuzz/reader_mutation_test.cpp)

hierarch_test(spatial_test model/spatial_test.cpp)
hierarch_sdk_test(urdf_model_builder_test model/urdf_model_builder_test.cpp)
# URDF <mimic> joints (refused, or independent on request) and frames declared in a config.
hierarch_sdk_test(mimic_joints_test model/mimic_joints_test.cpp)
hierarch_sdk_test(declared_frames_test problem/declared_frames_test.cpp)
hierarch_test(configuration_test model/configuration_test.cpp)
hierarch_test(dynamics_identities_test model/dynamics_identities_test.cpp)
hierarch_test(bullet_oracle_test model/bullet_oracle_test.cpp SANDBOX)
# Issue 17: ABA against the CRBA route, the LTL factorisation against dense LLT
# (and the upper-triangle CRBA it reads), A_G from the composite-inertia pass.
hierarch_test(articulated_body_test model/articulated_body_test.cpp)
hierarch_test(mass_matrix_ltl_test model/mass_matrix_ltl_test.cpp)
hierarch_test(centroidal_map_test model/centroidal_map_test.cpp)

# Allocation-counting tests: the counter interposes malloc for the whole
# executable, so each has its own main (no gtest_main).
add_library(hierarch_allocation_counter STATIC support/allocation_counter.cpp)
target_include_directories(hierarch_allocation_counter PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
function(hierarch_allocation_test name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE hierarch_allocation_counter hierarch_test_support GTest::gtest hierarch_warnings)
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60)
endfunction()
hierarch_allocation_test(no_allocation_test model/no_allocation_test.cpp)

# The replay page in headless Chromium (label browser; skipped without node, Chromium or npm).
if(HIERARCH_BUILD_SANDBOX)
  add_subdirectory(browser)
endif()

# The command line (cli/): without the sandbox, `model check` and `sandbox run` say so.
if(HIERARCH_BUILD_SANDBOX)
  set(HIERARCH_CLI_HAS_SANDBOX 1)
else()
  set(HIERARCH_CLI_HAS_SANDBOX 0)
endif()
hierarch_test(model_cli_test cli/model_cli_test.cpp)
target_compile_definitions(model_cli_test PRIVATE HIERARCH_CLI="$<TARGET_FILE:hierarch_cli>"
  HIERARCH_CLI_HAS_SANDBOX=${HIERARCH_CLI_HAS_SANDBOX})
add_dependencies(model_cli_test hierarch_cli)
hierarch_test(replay_cli_test cli/replay_cli_test.cpp SANDBOX)
target_compile_definitions(replay_cli_test PRIVATE HIERARCH_CLI="$<TARGET_FILE:hierarch_cli>")
add_dependencies(replay_cli_test hierarch_cli)
# `sandbox sweep` and `sandbox run --set` (overrides by path; K1 cut to 0.05-0.1 s).
hierarch_test(sandbox_sweep_cli_test cli/sandbox_sweep_cli_test.cpp SANDBOX)
target_compile_definitions(sandbox_sweep_cli_test PRIVATE HIERARCH_CLI="$<TARGET_FILE:hierarch_cli>"
  HIERARCH_SCENARIOS_DIR="${PROJECT_SOURCE_DIR}/sandbox/scenarios")
add_dependencies(sandbox_sweep_cli_test hierarch_cli hierarch_plugin_tasks hierarch_plugin_constraints
  hierarch_plugin_solver_ghc hierarch_plugin_solver_hqp)

# Problem formulation: tasks (plugins loaded by the registry at run time).
hierarch_sdk_test(task_rows_test tasks/task_rows_test.cpp)
add_dependencies(task_rows_test hierarch_plugin_tasks)

# Constraints (the `constraints` plugin, loaded by the registry at run time).
hierarch_sdk_test(constraint_rows_test constraints/constraint_rows_test.cpp)
add_dependencies(constraint_rows_test hierarch_plugin_constraints)
target_include_directories(constraint_rows_test PRIVATE ${PROJECT_SOURCE_DIR}/plugins/constraints)
hierarch_sdk_test(viable_joint_bounds_test constraints/viable_joint_bounds_test.cpp)
target_include_directories(viable_joint_bounds_test PRIVATE ${PROJECT_SOURCE_DIR}/plugins/constraints)
hierarch_allocation_test(constraint_no_allocation_test constraints/constraint_no_allocation_test.cpp)
add_dependencies(constraint_no_allocation_test hierarch_plugin_constraints)

# Plugin registry: load errors against test-only plugin libraries.
add_subdirectory(registry)
# The command line reports the registry's load problems as warnings (the same test plugins).
hierarch_test(plugin_warnings_cli_test cli/plugin_warnings_cli_test.cpp)
target_compile_definitions(plugin_warnings_cli_test PRIVATE HIERARCH_CLI="$<TARGET_FILE:hierarch_cli>"
  HIERARCH_CONFIGS_DIR="${PROJECT_SOURCE_DIR}/sandbox/configs" HIERARCH_TEST_PLUGIN_DIR="${CMAKE_CURRENT_BINARY_DIR}/registry/test_plugins")
add_dependencies(plugin_warnings_cli_test hierarch_cli hierarch_plugin_tasks hierarch_plugin_constraints
  hierarch_plugin_solver_weighted registry_test_plugin_test_dup_a registry_test_plugin_test_dup_b
  registry_test_plugin_test_abi999 registry_test_plugin_test_no_entry registry_test_plugin_test_null_info)
# The out-of-tree plugin template, built against this build installed to a prefix
# (HIERARCH_TEST_INSTALL_PREFIX), and an application built against the installed sandbox.
set(HIERARCH_TEST_INSTALL_PREFIX ${CMAKE_CURRENT_BINARY_DIR}/plugin_template/work/prefix)
add_subdirectory(plugin_template)
# The example applications (examples/), built against that installed prefix and run.
add_subdirectory(examples)
if(HIERARCH_BUILD_SANDBOX)
  add_subdirectory(installed_sandbox)
endif()
# The Python bindings (python/), when they are built: pytest, label `python`.
if(TARGET _hierarch)
  add_subdirectory(python)
endif()

# QP backends: active-set (built in), ipopt and nlopt (plugins, through the registry).
hierarch_test(qp_backends_test qp/qp_backends_test.cpp)
hierarch_test(least_squares_term_test qp/least_squares_term_test.cpp)
hierarch_test(active_set_hotstart_test qp/active_set_hotstart_test.cpp)
hierarch_test(active_set_accuracy_test qp/active_set_accuracy_test.cpp)
add_dependencies(qp_backends_test hierarch_plugin_qp_ipopt hierarch_plugin_qp_nlopt)
hierarch_allocation_test(qp_no_allocation_test qp/qp_no_allocation_test.cpp)

# The controller end to end (task, constraint and solver plugins).
# The solver-agnostic stack, the run-time hierarchy and the task sequencer (every solver plugin).
set(HIERARCH_ALL_SOLVERS hierarch_plugin_solver_weighted hierarch_plugin_solver_hqp hierarch_plugin_solver_ghc
  hierarch_plugin_solver_ghc_quasistatic hierarch_plugin_solver_tsid)
hierarch_test(controller_test problem/controller_test.cpp)
add_dependencies(controller_test hierarch_plugin_tasks hierarch_plugin_constraints hierarch_plugin_solver_weighted)

hierarch_sdk_test(controller_recovery_test problem/controller_recovery_test.cpp)
hierarch_sdk_test(stack_config_test problem/stack_config_test.cpp)
hierarch_sdk_test(controller_hierarchy_test problem/controller_hierarchy_test.cpp)
hierarch_sdk_test(task_sequencer_test sequencing/task_sequencer_test.cpp)
hierarch_allocation_test(controller_no_allocation_test problem/controller_no_allocation_test.cpp)
target_compile_definitions(controller_no_allocation_test PRIVATE HIERARCH_CONFIGS_DIR="${PROJECT_SOURCE_DIR}/sandbox/configs")
add_dependencies(controller_no_allocation_test hierarch_plugin_tasks hierarch_plugin_constraints ${HIERARCH_ALL_SOLVERS})
hierarch_test(solve_cli_test cli/solve_cli_test.cpp)
target_compile_definitions(solve_cli_test PRIVATE HIERARCH_CLI="$<TARGET_FILE:hierarch_cli>"
  HIERARCH_CONFIGS_DIR="${PROJECT_SOURCE_DIR}/sandbox/configs"
  HIERARCH_SCENARIOS_DIR="${PROJECT_SOURCE_DIR}/sandbox/scenarios"
  HIERARCH_CLI_HAS_SANDBOX=${HIERARCH_CLI_HAS_SANDBOX})
add_dependencies(solve_cli_test hierarch_cli hierarch_plugin_tasks hierarch_plugin_constraints hierarch_plugin_solver_weighted
  hierarch_plugin_qp_ipopt hierarch_plugin_qp_nlopt)

# Strict-hierarchy solvers (hqp, tsid) against each other, brute force and weighted.
hierarch_test(hierarchy_solvers_test solvers/hierarchy_solvers_test.cpp)
target_compile_definitions(hierarchy_solvers_test PRIVATE HIERARCH_CLI="$<TARGET_FILE:hierarch_cli>"
  HIERARCH_CONFIGS_DIR="${PROJECT_SOURCE_DIR}/sandbox/configs")
add_dependencies(hierarchy_solvers_test hierarch_cli hierarch_plugin_tasks hierarch_plugin_constraints
  hierarch_plugin_solver_weighted hierarch_plugin_solver_hqp hierarch_plugin_solver_tsid hierarch_plugin_qp_ipopt)
# TSID force distribution (issue 6: momentum, min-torque).
hierarch_test(tsid_force_distribution_test solvers/tsid_force_distribution_test.cpp)
add_dependencies(tsid_force_distribution_test hierarch_plugin_tasks hierarch_plugin_constraints
  hierarch_plugin_solver_tsid)
# HQP with the torques eliminated first against the full elimination of the hard rows.
hierarch_test(hqp_torque_elimination_test solvers/hqp_torque_elimination_test.cpp)
add_dependencies(hqp_torque_elimination_test hierarch_plugin_tasks hierarch_plugin_constraints hierarch_plugin_solver_hqp)
hierarch_test(hqp_warm_levels_test solvers/hqp_warm_levels_test.cpp)
add_dependencies(hqp_warm_levels_test hierarch_plugin_tasks hierarch_plugin_constraints hierarch_plugin_solver_hqp)
# HQP's singularity-robust damping: the filter and the solver near a singularity.
hierarch_test(hqp_singular_damping_test solvers/hqp_singular_damping_test.cpp)
add_dependencies(hqp_singular_damping_test hierarch_plugin_tasks hierarch_plugin_constraints hierarch_plugin_solver_hqp)
hierarch_allocation_test(single_entry_rows_test solvers/single_entry_rows_test.cpp)
hierarch_allocation_test(selection_least_squares_test solvers/selection_least_squares_test.cpp)
hierarch_allocation_test(solver_no_allocation_test solvers/solver_no_allocation_test.cpp)
target_compile_definitions(solver_no_allocation_test PRIVATE HIERARCH_CONFIGS_DIR="${PROJECT_SOURCE_DIR}/sandbox/configs")
add_dependencies(solver_no_allocation_test hierarch_plugin_tasks hierarch_plugin_constraints
  hierarch_plugin_solver_hqp hierarch_plugin_solver_tsid)

# GHC solvers (ghc, ghc-quasistatic); the comparisons load the hqp plugin, the
# dense reference the ipopt backend.
hierarch_test(ghc_solver_test solvers/ghc_solver_test.cpp)
add_dependencies(ghc_solver_test hierarch_plugin_tasks hierarch_plugin_constraints hierarch_plugin_solver_ghc
  hierarch_plugin_solver_hqp hierarch_plugin_qp_ipopt)
hierarch_test(ghc_quasistatic_test solvers/ghc_quasistatic_test.cpp)
add_dependencies(ghc_quasistatic_test hierarch_plugin_tasks hierarch_plugin_constraints hierarch_plugin_solver_ghc_quasistatic)
hierarch_allocation_test(ghc_no_allocation_test solvers/ghc_no_allocation_test.cpp)
add_dependencies(ghc_no_allocation_test hierarch_plugin_tasks hierarch_plugin_constraints hierarch_plugin_solver_ghc
  hierarch_plugin_solver_ghc_quasistatic)
target_compile_definitions(ghc_no_allocation_test PRIVATE HIERARCH_CONFIGS_DIR="${PROJECT_SOURCE_DIR}/sandbox/configs")

# Bullet sandbox (issue 5): scenario parsing, the spring table, a short K1 run;
# log_instant_test: every log row describes one instant.
if(HIERARCH_BUILD_SANDBOX)
foreach(sandbox_test scenario_parsing_test spring_table_test k1_run_test kuka_scenarios_test balance_scenarios_test
    table_push_scenarios_test icub_balance_test icub_table_push_test icub_ft_sensing_test robot_colliders_test
    balance_h2b_test log_instant_test replay_page_test push_scenario_test controller_replay_test)
  hierarch_test(${sandbox_test} sandbox/${sandbox_test}.cpp SANDBOX)
  target_compile_definitions(${sandbox_test} PRIVATE HIERARCH_SCENARIOS_DIR="${PROJECT_SOURCE_DIR}/sandbox/scenarios")
  add_dependencies(${sandbox_test} hierarch_plugin_tasks hierarch_plugin_constraints hierarch_plugin_solver_ghc
                   hierarch_plugin_solver_hqp hierarch_plugin_solver_weighted hierarch_plugin_solver_tsid
                   hierarch_plugin_solver_ghc_quasistatic)
endforeach()
# CoM rms error bounds (m), measured in docs/results.md (H2 / H3).
target_compile_definitions(balance_scenarios_test PRIVATE COM_RMS_BOUND=1e-3   # measured 1.3e-4 m (H2a)
                                                          H3_COM_RMS_BOUND=1.5e-3)  # H3: 6.5e-4 m over the test's 5.5 s
# iCub (../shared/models/icub_genova04, skipped when absent): shortened runs and bounds, docs/results.md (iCub).
target_compile_definitions(icub_balance_test PRIVATE ICUB_H2A_SECONDS=4.0 ICUB_H3_SECONDS=2.5
                                                     ICUB_COM_RMS_BOUND=1e-3 ICUB_H3_COM_RMS_BOUND=2e-3
                                                     ICUB_SLIP_BOUND=4e-3 ICUB_TORQUE_RATIO=0.85)
# iCub H2(b): 15 s of the scenario's 20 (the 20 s took 14-16 s wall on the shared 2-core machine,
# 15 s take 8-12 s; the posture has settled from 5 s on). Measured over these 15 s: S3 at 1.377 s,
# S5 at 1.645 s; arm force rms 0.069 / 0.094 N (r / l, pooled 0.083), CoM rms 2.1e-4 m, foot slip
# 0.24 mm, posture error at the end 0.26 rad, max |qdot| 1.14 rad/s, estimation rms 0.0010 /
# 0.0017 N (l / r sole), 0.008 / 0.020 N (r / l forearm taxel), pooled 0.011 N; Bullet's CoPs
# >= 3.05 cm inside the soles after the first step. (20 s: docs/results.md, H2(b) on iCub.)
target_compile_definitions(icub_balance_test PRIVATE ICUB_H2B_SECONDS=15.0 ICUB_H2B_COM_RMS_BOUND=6e-4
  ICUB_H2B_ARM_FORCE_BOUND=0.3 ICUB_H2B_FOOT_ESTIMATION_BOUND=0.01 ICUB_H2B_ARM_ESTIMATION_BOUND=0.06
  ICUB_H2B_SLIP_BOUND=1.5e-3 ICUB_H2B_POSTURE_BOUND=0.5 ICUB_H2B_JOINT_VELOCITY_BOUND=2.5)
# H2(b) bounds, measured in docs/results.md (H2(b)) over the test's duration.
# Measured over the full 20 s: arm force rms 0.32 / 0.16 N (r / l), CoM rms 2.6e-4 m, foot slip
# 1.36 mm (a creep of about 0.07 mm/s), posture error 0.11 rad at the end, max |qdot| 1.50 rad/s,
# estimation rms 0.12 / 0.14 N (feet), 0.018 / 0.0016 N (forearms).
target_compile_definitions(balance_h2b_test PRIVATE H2B_DURATION=20.0 H2B_COM_RMS_BOUND=5e-4
  H2B_ARM_FORCE_BOUND=0.6 H2B_FOOT_ESTIMATION_BOUND=0.3 H2B_ARM_ESTIMATION_BOUND=0.06
  H2B_SLIP_BOUND=2.5e-3 H2B_POSTURE_BOUND=0.2 H2B_JOINT_VELOCITY_BOUND=2.5)
# iCub H1 (table push, quasi-static GHC): 8.4 s of each rearrangement period, docs/results.md (H1, iCub).
target_compile_definitions(icub_table_push_test PRIVATE ICUB_H1_SECONDS=8.4)
endif()

# Estimation from F/T sensors (sensor joints, sub-trees, contact wrenches) and CoP / FRI.
hierarch_test(sensor_joints_test estimation/sensor_joints_test.cpp)
hierarch_test(contact_wrench_estimator_test estimation/contact_wrench_estimator_test.cpp)
hierarch_test(center_of_pressure_test estimation/center_of_pressure_test.cpp)
hierarch_allocation_test(estimation_no_allocation_test estimation/estimation_no_allocation_test.cpp)
# H4: Bullet F/T readings against the SDK and the estimator (humanoid32, fixed base).
# bullet_joint_feedback_test: Bullet's own joint feedback on a hand-built chain (the defect).
if(HIERARCH_BUILD_SANDBOX)
  hierarch_test(bullet_joint_feedback_test sandbox/bullet_joint_feedback_test.cpp SANDBOX)
  hierarch_allocation_test(ft_no_allocation_test sandbox/ft_no_allocation_test.cpp)
  target_link_libraries(ft_no_allocation_test PRIVATE hierarch_sandbox)
  hierarch_test(ft_sensing_test sandbox/ft_sensing_test.cpp SANDBOX)
  target_compile_definitions(ft_sensing_test PRIVATE HIERARCH_SCENARIOS_DIR="${PROJECT_SOURCE_DIR}/sandbox/scenarios")
  add_dependencies(ft_sensing_test hierarch_plugin_tasks hierarch_plugin_constraints hierarch_plugin_solver_ghc)
endif()
