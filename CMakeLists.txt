cmake_minimum_required(VERSION 3.25)
project(hierarch VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/lib)
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/lib)

option(HIERARCH_BUILD_TESTS "Build the test suite" ON)
option(HIERARCH_BUILD_BENCHMARKS "Build the benchmarks" ON)
option(HIERARCH_BUILD_SANDBOX "Build the Bullet sandbox (and the command line's model check and sandbox run)" ON)
option(HIERARCH_BUILD_PYTHON "Build the Python bindings (python/; skipped when pybind11 or numpy is missing)" ON)

# Warnings are errors-in-waiting: keep the tree clean under them.
add_library(hierarch_warnings INTERFACE)
target_compile_options(hierarch_warnings INTERFACE -Wall -Wextra -Wpedantic)

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(urdfdom REQUIRED)
find_package(console_bridge REQUIRED)

find_package(yaml-cpp REQUIRED)
list(APPEND CMAKE_MODULE_PATH ${PROJECT_SOURCE_DIR}/cmake)
include(HierarchPlugin)

add_subdirectory(sdk)
add_subdirectory(tasks)
add_subdirectory(plugins)
add_subdirectory(solvers)
# install(): libhierarch.so, headers and the CMake package (lib/cmake/hierarch)
include(HierarchPackage)

if(HIERARCH_BUILD_SANDBOX)
  find_package(PkgConfig REQUIRED)
  pkg_check_modules(BULLET REQUIRED IMPORTED_TARGET bullet-float64)
  add_subdirectory(sandbox)
endif()
# The `hierarch` command line (solve and model info need only the SDK).
add_subdirectory(cli)
# `import hierarch` (python/, docs/python.md): built when pybind11 and numpy are found.
if(HIERARCH_BUILD_PYTHON)
  add_subdirectory(python)
endif()

if(HIERARCH_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  add_subdirectory(tests)
endif()

if(HIERARCH_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
  add_subdirectory(bench)
endif()
