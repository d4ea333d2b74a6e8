# cmake -DPREFIX=... -DHIERARCH_SOURCE_DIR=... -DEXAMPLE_SOURCE_DIR=... -DEXAMPLE_BUILD_DIR=...
#       -DEXAMPLE=<executable> [-DGENERATOR=...] [-DCXX_COMPILER=...] [-DBUILD_CONFIG=...] -P check_example.cmake
#
# Configures and builds one example against the installed prefix only (never
# the source tree's headers), runs it and prints its output; fails on any
# non-zero exit.
cmake_minimum_required(VERSION 3.25)

foreach(var PREFIX HIERARCH_SOURCE_DIR EXAMPLE_SOURCE_DIR EXAMPLE_BUILD_DIR EXAMPLE)
  if(NOT DEFINED ${var} OR "${${var}}" STREQUAL "")
    message(FATAL_ERROR "check_example.cmake: -D${var}=... is required")
  endif()
endforeach()
if(NOT BUILD_CONFIG)
  set(BUILD_CONFIG Release)
endif()

function(run step)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE result OUTPUT_VARIABLE output ERROR_VARIABLE output)
  if(NOT result EQUAL 0)
    string(REPLACE ";" " " command "${ARGN}")
    message(FATAL_ERROR "${step} failed (${result}):\n  ${command}\n${output}")
  endif()
  message(STATUS "${step}: ok\n${output}")
endfunction()

file(REMOVE_RECURSE "${EXAMPLE_BUILD_DIR}")
set(configure_args -S "${EXAMPLE_SOURCE_DIR}" -B "${EXAMPLE_BUILD_DIR}" "-DCMAKE_PREFIX_PATH=${PREFIX}"
  "-DCMAKE_BUILD_TYPE=${BUILD_CONFIG}" -DCMAKE_FIND_USE_PACKAGE_REGISTRY=OFF -DCMAKE_EXPORT_COMPILE_COMMANDS=ON)
if(GENERATOR)
  list(APPEND configure_args -G "${GENERATOR}")
endif()
if(CXX_COMPILER)
  list(APPEND configure_args "-DCMAKE_CXX_COMPILER=${CXX_COMPILER}")
endif()
run("configure ${EXAMPLE}" ${CMAKE_COMMAND} ${configure_args})
run("build ${EXAMPLE}" ${CMAKE_COMMAND} --build "${EXAMPLE_BUILD_DIR}" --config "${BUILD_CONFIG}" --parallel 2)

file(READ "${EXAMPLE_BUILD_DIR}/compile_commands.json" commands)
string(FIND "${commands}" "${HIERARCH_SOURCE_DIR}/sdk/include" source_include)
if(NOT source_include EQUAL -1)
  message(FATAL_ERROR "${EXAMPLE} was compiled against ${HIERARCH_SOURCE_DIR}/sdk/include, not the install")
endif()
run("run ${EXAMPLE}" "${EXAMPLE_BUILD_DIR}/${EXAMPLE}")
