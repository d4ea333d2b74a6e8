# Helpers of the cmake -P scripts that build a program against the INSTALLED
# SDK (tests/plugin_template, tests/installed_sandbox, tests/examples):
#
#   require_variables(script VAR...)      every -DVAR=... given, else fail
#   run(<step> <command...>)              runs a command, fails with its output
#   build_against_prefix(name source build prefix)
#       configures (only the prefix on CMAKE_PREFIX_PATH) and builds `source`
#       into `build`, then checks that nothing was compiled against the
#       source tree's headers (HIERARCH_SOURCE_DIR/sdk or /sandbox include).
# GENERATOR, CXX_COMPILER and BUILD_CONFIG (default Release) are read if set.

function(require_variables script)
  foreach(var ${ARGN})
    if(NOT DEFINED ${var} OR "${${var}}" STREQUAL "")
      message(FATAL_ERROR "${script}: -D${var}=... is required")
    endif()
  endforeach()
endfunction()

function(run step)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE result OUTPUT_VARIABLE output ERROR_VARIABLE output)
  if(NOT result EQUAL 0)
    string(REPLACE ";" " " command "${ARGN}")
    message(FATAL_ERROR "${step} failed (${result}):\n  ${command}\n${output}")
  endif()
  set(last_output "${output}" PARENT_SCOPE)
  message(STATUS "${step}: ok\n${output}")
endfunction()

function(build_against_prefix name source build prefix)
  if(NOT BUILD_CONFIG)
    set(BUILD_CONFIG Release)
  endif()
  file(REMOVE_RECURSE "${build}")
  set(args -S "${source}" -B "${build}" "-DCMAKE_PREFIX_PATH=${prefix}" "-DCMAKE_BUILD_TYPE=${BUILD_CONFIG}"
      -DCMAKE_FIND_USE_PACKAGE_REGISTRY=OFF -DCMAKE_EXPORT_COMPILE_COMMANDS=ON)
  if(GENERATOR)
    list(APPEND args -G "${GENERATOR}")
  endif()
  if(CXX_COMPILER)
    list(APPEND args "-DCMAKE_CXX_COMPILER=${CXX_COMPILER}")
  endif()
  run("configure ${name}" ${CMAKE_COMMAND} ${args})
  run("build ${name}" ${CMAKE_COMMAND} --build "${build}" --config "${BUILD_CONFIG}" --parallel 2)
  file(READ "${build}/compile_commands.json" commands)
  foreach(dir sdk/include sandbox/include)
    string(FIND "${commands}" "${HIERARCH_SOURCE_DIR}/${dir}" at)
    if(NOT at EQUAL -1)
      message(FATAL_ERROR "${name} was compiled against ${HIERARCH_SOURCE_DIR}/${dir}, not the install")
    endif()
  endforeach()
endfunction()
