# cmake -DPREFIX=... -DCONSUMER_SOURCE_DIR=... -DCONSUMER_BUILD_DIR=... -DURDF=...
#       -DHIERARCH_SOURCE_DIR=... [-DHAS_REPLAY=ON] [-DGENERATOR=...] [-DCXX_COMPILER=...] [-DBUILD_CONFIG=...]
#       -P check_sandbox_consumer.cmake
#
# Configures and builds the consumer application (tests/installed_sandbox/consumer)
# against the Hierarch installed to PREFIX (by the template_plugin_build fixture),
# checks that it compiled against the installed sandbox headers, not the source
# tree's, and runs it on URDF; with HAS_REPLAY, that the installed `hierarch
# replay` finds the replay page's installed assets.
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

# The replay page's assets beside the installed library, found by the installed
# command line without the build tree's (HIERARCH_REPLAY_ASSETS unset).
if(HAS_REPLAY)
  set(run_dir "${CONSUMER_BUILD_DIR}/replay_run")
  file(WRITE "${run_dir}/log.csv" "time,q_a\n0,1\n0.01,2\n")
  file(WRITE "${run_dir}/scene.json" "{}")
  unset(ENV{HIERARCH_REPLAY_ASSETS})
  run("hierarch replay from the prefix" "${PREFIX}/bin/hierarch" replay "${run_dir}")
  file(SIZE "${run_dir}/replay.html" page_size)
  file(SIZE "${PREFIX}/share/hierarch/replay/replay.js" script_size)
  if(page_size LESS script_size)
    message(FATAL_ERROR "${run_dir}/replay.html (${page_size} bytes) lacks the installed script (${script_size} bytes)")
  endif()
endif()

build_against_prefix(consumer "${CONSUMER_SOURCE_DIR}" "${CONSUMER_BUILD_DIR}" "${PREFIX}")
run("run the consumer" "${CONSUMER_BUILD_DIR}/simulate_my_robot" "${URDF}")
