# The Bullet sandbox library: the multibody builder and dynamics oracle, model
# check, the closed-loop scenarios (world, director, runner and its probes).
# Installed with its headers as hierarch::sandbox in the hierarch CMake
# package (cmake/HierarchPackage.cmake).
add_library(hierarch_sandbox SHARED
  src/bullet_multibody_builder.cpp
  src/bullet_dynamics_oracle.cpp
  src/model_check.cpp
  src/bullet_state_mapping.cpp
  src/bullet_link_colliders.cpp
  src/spring_table.cpp
  src/simulation_world.cpp
  src/scenario_parser.cpp
  src/yaml_overrides.cpp
  src/robot_collider.cpp
  src/push_sequence.cpp
  src/lemniscate_trajectory.cpp
  src/scenario_director.cpp
  src/simulation_log.cpp
  src/run_metrics.cpp
  src/gnuplot_plots.cpp
  src/controller_queries.cpp
  src/force_task_feedback.cpp
  # probes: one measurement of a run each (columns, metrics, plots)
  src/probes/scene_lookup.cpp
  src/probes/joint_probe.cpp
  src/probes/hierarchy_probe.cpp
  src/probes/scene_contact_probe.cpp
  src/probes/obstacle_probe.cpp
  src/probes/contact_force_probe.cpp
  src/probes/ft_sensing_probe.cpp
  src/probes/arm_force_probe.cpp
  src/probes/end_effector_probe.cpp
  src/probes/solver_probe.cpp
  src/probes/push_probe.cpp
  src/probes/balance_probe.cpp
  src/probes/link_contact_probe.cpp
  src/probes/task_frame_probe.cpp
  # the browser replay of a run (docs/replay.md): scene.json and replay.html
  src/scene_description.cpp
  src/log_table.cpp
  src/replay_log_data.cpp
  src/replay_assets.cpp
  src/replay_page.cpp
  src/simulation_runner.cpp
  # a recorded run replayed through Controller::update alone (docs/performance.md)
  src/controller_input_tape.cpp
  src/controller_replay.cpp
)
add_library(hierarch::sandbox ALIAS hierarch_sandbox)

# The replay page's script, bundled with npm at build time (replay/CMakeLists.txt:
# HIERARCH_BUILD_REPLAY, HIERARCH_HAS_REPLAY, HIERARCH_REPLAY_ASSETS_DIR).
add_subdirectory(replay)
set_source_files_properties(src/replay_assets.cpp PROPERTIES COMPILE_DEFINITIONS
  "HIERARCH_REPLAY_BUILD_DIR=\"${HIERARCH_REPLAY_ASSETS_DIR}\";HIERARCH_REPLAY_INSTALL_DIR=\"${HIERARCH_REPLAY_INSTALL_DIR}\"")
target_include_directories(hierarch_sandbox PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${HIERARCH_INSTALL_INCLUDE_DIR}>)
target_include_directories(hierarch_sandbox PRIVATE ${urdfdom_INCLUDE_DIRS})
target_link_libraries(hierarch_sandbox
  PUBLIC hierarch PkgConfig::BULLET
  PRIVATE ${urdfdom_LIBRARIES} ${CMAKE_DL_LIBS} hierarch_warnings)
set_target_properties(hierarch_sandbox PROPERTIES
  EXPORT_NAME sandbox
  VERSION ${PROJECT_VERSION} SOVERSION 0
  INSTALL_RPATH "$ORIGIN")

install(TARGETS hierarch_sandbox EXPORT hierarchSandboxTargets
  LIBRARY DESTINATION ${HIERARCH_INSTALL_LIB_DIR})
install(DIRECTORY include/hierarch
  DESTINATION ${HIERARCH_INSTALL_INCLUDE_DIR}
  FILES_MATCHING PATTERN "*.hpp")
install(EXPORT hierarchSandboxTargets
  NAMESPACE hierarch::
  FILE hierarchSandboxTargets.cmake
  DESTINATION ${HIERARCH_INSTALL_CMAKE_DIR})
