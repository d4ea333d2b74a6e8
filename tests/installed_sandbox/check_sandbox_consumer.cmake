# cmake -DPREFIX=... -DCONSUMER_SOURCE_DIR=... -DCONSUMER_BUILD_DIR=... -DURDF=...
#       -DHIERARCH_SOURCE_DIR=... [-DGENERATOR=...] [-DCXX_COMPILER=...] [-DBUILD_CONFIG=...]
#       -P check_sandbox_consumer.cmake
#
# Configures and builds the consumer application (tests/installed_sandbox/consumer)
# against the Hierarch installed to PREFIX (by the template_plugin_build fixture),
# checks that it compiled against the installed sandbox headers, not the source
# tree's, and runs it on URDF.
cmake_minimum_required(VERSION 3.25)
include(${CMAKE_CURRENT_LIST_DIR}/../support/against_installed_prefix.cmake)
require_variables(check_sandbox_consumer.cmake PREFIX CONSUMER_SOURCE_DIR CONSUMER_BUILD_DIR URDF HIERARCH_SOURCE_DIR)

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

build_against_prefix(consumer "${CONSUMER_SOURCE_DIR}" "${CONSUMER_BUILD_DIR}" "${PREFIX}")
run("run the consumer" "${CONSUMER_BUILD_DIR}/simulate_my_robot" "${URDF}")
