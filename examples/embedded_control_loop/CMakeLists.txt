# An application that embeds Hierarch (README, "Use Hierarch as an SDK"):
#
#   cmake -S . -B build -DCMAKE_PREFIX_PATH=<where Hierarch is installed>
#   cmake --build build
#   build/embedded_control_loop [kuka_reaching.yaml]
cmake_minimum_required(VERSION 3.25)
project(embedded_control_loop LANGUAGES CXX)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

# hierarch::hierarch: headers, libhierarch.so, C++17, Eigen and yaml-cpp. The
# task, constraint and solver plugins are found at run time by the registry
# (<prefix>/lib/hierarch/plugins, or HIERARCH_PLUGIN_PATH).
find_package(hierarch 0.1 REQUIRED)

add_executable(embedded_control_loop main.cpp)
target_link_libraries(embedded_control_loop PRIVATE hierarch::hierarch)
target_compile_options(embedded_control_loop PRIVATE -Wall -Wextra -Wpedantic)
target_compile_definitions(embedded_control_loop PRIVATE
  EXAMPLE_CONFIG="${CMAKE_CURRENT_SOURCE_DIR}/kuka_reaching.yaml")
