add_library(hierarch SHARED
  # rigid-body model
  src/model/urdf_model_builder.cpp
  src/model/add_frame.cpp
  src/model/model.cpp
  src/model/data.cpp
  src/model/configuration.cpp
  src/model/kinematics.cpp
  src/model/frame_jacobian.cpp
  src/model/crba.cpp
  src/model/rnea.cpp
  src/model/forward_dynamics.cpp
  src/model/mass_matrix_ltl.cpp
  src/model/articulated_body.cpp
  src/model/center_of_mass.cpp
  src/model/centroidal.cpp
  src/model/kinetic_energy.cpp
  # estimation from F/T sensors, CoP / FRI
  src/estimation/sensor_sub_trees.cpp
  src/estimation/contact_wrench_estimator.cpp
  src/estimation/center_of_pressure.cpp
  # configuration and registry
  src/config/closest_name.cpp
  src/config/config_node.cpp
  # JSON output (metrics.json, the command line's --json)
  src/io/json_writer.cpp
  src/registry/elf_layout_check.cpp
  src/registry/plugin_registry.cpp
  # control problem
  src/problem/variable_layout.cpp
  src/problem/task.cpp
  src/problem/constraint.cpp
  src/problem/elastic_relaxation.cpp
  src/problem/fallback_policy.cpp
  src/problem/controller_recovery.cpp
  src/problem/controller.cpp
  src/problem/robot_state_reader.cpp
  src/problem/declared_frames.cpp
  src/problem/stack_config.cpp
  src/problem/priority_schedule.cpp
  src/problem/controller_hierarchy.cpp
  src/problem/solution_blend.cpp
  # run-time sequencing: controller events, timelines, the task-sequencing state machine
  src/sequencing/controller_event.cpp
  src/sequencing/event_timeline.cpp
  src/sequencing/task_sequencer.cpp
  # QP layer
  src/qp/qp_problem.cpp
  src/qp/active_set_qp.cpp
  src/qp/active_set_factorisation.cpp
  src/qp/active_set_hotstart.cpp
  src/qp/active_set_null_space_check.cpp
  src/qp/active_set_refinement.cpp
  src/qp/builtin_qp_backends.cpp
  src/qp/qp_options_reader.cpp
)
add_library(hierarch::hierarch ALIAS hierarch)
# Users of the SDK (in tree, or through the installed package) compile as C++17 at least.
target_compile_features(hierarch PUBLIC cxx_std_17)
target_include_directories(hierarch PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:include>)
target_link_libraries(hierarch
  PUBLIC Eigen3::Eigen yaml-cpp
  PRIVATE ${urdfdom_LIBRARIES} ${console_bridge_LIBRARIES} ${CMAKE_DL_LIBS} hierarch_warnings)
target_include_directories(hierarch PRIVATE ${urdfdom_INCLUDE_DIRS})
target_compile_definitions(hierarch PRIVATE
  HIERARCH_INSTALL_PLUGIN_DIR="${CMAKE_INSTALL_PREFIX}/lib/hierarch/plugins")
set_target_properties(hierarch PROPERTIES VERSION ${PROJECT_VERSION} SOVERSION 0)
