# The `hierarch` command line. `solve` and `model info` need only the SDK;
# `model check` (the Bullet dynamics oracle) and `sandbox run` come with the
# sandbox, and say that the build has none when it was not built.
add_executable(hierarch_cli
  main.cpp
  command_line.cpp
  plugin_warnings.cpp
  controller_overrides.cpp
  model_info_command.cpp
  solve_command.cpp
)
set_target_properties(hierarch_cli PROPERTIES OUTPUT_NAME hierarch INSTALL_RPATH "$ORIGIN/../lib")
target_link_libraries(hierarch_cli PRIVATE hierarch hierarch_warnings)
if(HIERARCH_BUILD_SANDBOX)
  target_sources(hierarch_cli PRIVATE model_check_command.cpp sandbox_run_command.cpp sandbox_sweep_command.cpp replay_command.cpp progress_bar.cpp)
  target_link_libraries(hierarch_cli PRIVATE hierarch_sandbox)
else()
  target_sources(hierarch_cli PRIVATE without_sandbox_commands.cpp)
endif()

install(TARGETS hierarch_cli RUNTIME DESTINATION bin)
