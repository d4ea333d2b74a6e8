# cmake -DPREFIX=... -DCONSUMER_SOURCE_DIR=... -DCONSUMER_BUILD_DIR=... -DURDF=...
#       -DHIERARCH_SOURCE_DIR=... [-DGENERATOR=...] [-DCXX_COMPILER=...] [-DBUILD_CONFIG=...]
#       -P check_sandbox_consumer.cmake
#
# Configures and builds the consumer application (tests/installed_sandbox/consumer)
# against the Hierarch installed to PREFIX (by the template_plugin_build fixture),
# checks that it compiled against the installed sandbox headers, not the source
# tree's, and runs it on URDF.
cmake_minimum_required(VERSION 3.25)

foreach(var PREFIX CONSUMER_SOURCE_DIR CONSUMER_BUILD_DIR URDF HIERARCH_SOURCE_DIR)
  if(NOT DEFINED ${var} OR "${${var}}" STREQUAL "")
    message(FATAL_ERROR "check_sandbox_consumer.cmake: -D${var}=... is required")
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

foreach(f include/hierarch/sandbox/simulation_world.hpp include/hierarch/sandbox/simulation_runner.hpp
          lib/cmake/hierarch/hierarchSandboxTargets.cmake)
  if(NOT EXISTS "${PREFIX}/${f}")
    message(FATAL_ERROR "missing after install: ${PREFIX}/${f}")
  endif()
endforeach()
file(GLOB libraries "${PREFIX}/lib/libhierarch_sandbox.so*")
if(NOT libraries)
  message(FATAL_ERROR "no libhierarch_sandbox.so in ${PREFIX}/lib")
endif()

file(REMOVE_RECURSE "${CONSUMER_BUILD_DIR}")
set(configure_args -S "${CONSUMER_SOURCE_DIR}" -B "${CONSUMER_BUILD_DIR}" "-DCMAKE_PREFIX_PATH=${PREFIX}"
  "-DCMAKE_BUILD_TYPE=${BUILD_CONFIG}" -DCMAKE_FIND_USE_PACKAGE_REGISTRY=OFF -DCMAKE_EXPORT_COMPILE_COMMANDS=ON)
if(GENERATOR)
  list(APPEND configure_args -G "${GENERATOR}")
endif()
if(CXX_COMPILER)
  list(APPEND configure_args "-DCMAKE_CXX_COMPILER=${CXX_COMPILER}")
endif()
run("configure the consumer" ${CMAKE_COMMAND} ${configure_args})
run("build the consumer" ${CMAKE_COMMAND} --build "${CONSUMER_BUILD_DIR}" --config "${BUILD_CONFIG}" --parallel 2)

file(READ "${CONSUMER_BUILD_DIR}/compile_commands.json" commands)
string(FIND "${commands}" "${HIERARCH_SOURCE_DIR}/sandbox/include" source_include)
if(NOT source_include EQUAL -1)
  message(FATAL_ERROR "the consumer was compiled against ${HIERARCH_SOURCE_DIR}/sandbox/include, not the install")
endif()
run("run the consumer" "${CONSUMER_BUILD_DIR}/simulate_my_robot" "${URDF}")
