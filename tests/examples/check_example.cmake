# cmake -DPREFIX=... -DHIERARCH_SOURCE_DIR=... -DEXAMPLE_SOURCE_DIR=... -DEXAMPLE_BUILD_DIR=...
#       -DEXAMPLE=<executable> [-DGENERATOR=...] [-DCXX_COMPILER=...] [-DBUILD_CONFIG=...] -P check_example.cmake
#
# Configures and builds one example against the installed prefix only, runs it
# and prints its output; fails on any non-zero exit.
cmake_minimum_required(VERSION 3.25)
include(${CMAKE_CURRENT_LIST_DIR}/../support/against_installed_prefix.cmake)
require_variables(check_example.cmake PREFIX HIERARCH_SOURCE_DIR EXAMPLE_SOURCE_DIR EXAMPLE_BUILD_DIR EXAMPLE)
build_against_prefix(${EXAMPLE} "${EXAMPLE_SOURCE_DIR}" "${EXAMPLE_BUILD_DIR}" "${PREFIX}")
run("run ${EXAMPLE}" "${EXAMPLE_BUILD_DIR}/${EXAMPLE}")
