add_executable(hierarch_bench model_benchmarks.cpp qp_benchmarks.cpp solver_benchmarks.cpp hqp_warm_benchmarks.cpp)
set_target_properties(hierarch_bench PROPERTIES OUTPUT_NAME hierarch-bench)
target_link_libraries(hierarch_bench PRIVATE hierarch benchmark::benchmark benchmark::benchmark_main hierarch_warnings)
get_filename_component(HIERARCH_BENCH_SHARED_MODELS_DIR ${PROJECT_SOURCE_DIR}/../shared/models ABSOLUTE)
target_compile_definitions(hierarch_bench PRIVATE HIERARCH_MODELS_DIR="${PROJECT_SOURCE_DIR}/sandbox/models"
  HIERARCH_SHARED_MODELS_DIR="${HIERARCH_BENCH_SHARED_MODELS_DIR}")
# QP benchmarks: the random-QP generator of the tests; the plugin backends at run time.
target_include_directories(hierarch_bench PRIVATE ${PROJECT_SOURCE_DIR}/tests)
add_dependencies(hierarch_bench hierarch_plugin_qp_ipopt hierarch_plugin_qp_nlopt)
# Solver benchmarks: the task, constraint and solver plugins at run time.
add_dependencies(hierarch_bench hierarch_plugin_tasks hierarch_plugin_constraints hierarch_plugin_solver_weighted
  hierarch_plugin_solver_hqp hierarch_plugin_solver_tsid)
# GHC computation time, the set-up of the GHC paper's Fig. 16 (plugins at run time).
add_executable(hierarch_ghc_bench ghc_benchmarks.cpp)
set_target_properties(hierarch_ghc_bench PROPERTIES OUTPUT_NAME hierarch-ghc-bench)
target_link_libraries(hierarch_ghc_bench PRIVATE hierarch benchmark::benchmark benchmark::benchmark_main hierarch_warnings)
target_compile_definitions(hierarch_ghc_bench PRIVATE HIERARCH_MODELS_DIR="${PROJECT_SOURCE_DIR}/sandbox/models")
add_dependencies(hierarch_ghc_bench hierarch_plugin_tasks hierarch_plugin_constraints hierarch_plugin_solver_ghc)
# Controller replay: shipped scenarios recorded in the sandbox, replayed through
# Controller::update alone (needs the sandbox, hence Bullet).
if(HIERARCH_BUILD_SANDBOX)
  add_executable(hierarch_replay_bench controller_replay_benchmarks.cpp)
  set_target_properties(hierarch_replay_bench PROPERTIES OUTPUT_NAME hierarch-replay-bench)
  target_link_libraries(hierarch_replay_bench PRIVATE hierarch_sandbox benchmark::benchmark benchmark::benchmark_main
    hierarch_warnings)
  target_compile_definitions(hierarch_replay_bench PRIVATE HIERARCH_SCENARIOS_DIR="${PROJECT_SOURCE_DIR}/sandbox/scenarios")
  add_dependencies(hierarch_replay_bench hierarch_plugin_tasks hierarch_plugin_constraints hierarch_plugin_solver_ghc
    hierarch_plugin_solver_hqp hierarch_plugin_solver_tsid hierarch_plugin_solver_weighted)
endif()
