add_library(hierarch_sandbox SHARED
  src/bullet_multibody_builder.cpp
  src/bullet_dynamics_oracle.cpp
  src/model_check.cpp
  src/bullet_state_mapping.cpp
  src/bullet_link_colliders.cpp
  src/spring_table.cpp
  src/simulation_world.cpp
  src/scenario_parser.cpp
  src/robot_collider.cpp
  src/lemniscate_trajectory.cpp
  src/priority_mirror.cpp
  src/scenario_director.cpp
  src/simulation_log.cpp
  src/run_metrics.cpp
  src/gnuplot_plots.cpp
  src/controller_config_tasks.cpp
  src/force_task_feedback.cpp
  src/simulation_runner.cpp
)
add_library(hierarch::sandbox ALIAS hierarch_sandbox)
target_include_directories(hierarch_sandbox PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_include_directories(hierarch_sandbox PRIVATE ${urdfdom_INCLUDE_DIRS})
target_link_libraries(hierarch_sandbox
  PUBLIC hierarch PkgConfig::BULLET
  PRIVATE ${urdfdom_LIBRARIES} hierarch_warnings)

install(TARGETS hierarch_sandbox LIBRARY DESTINATION lib)
set_target_properties(hierarch_sandbox PROPERTIES INSTALL_RPATH "$ORIGIN")
