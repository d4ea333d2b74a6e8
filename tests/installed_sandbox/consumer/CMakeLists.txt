# An application that simulates its own robot with the INSTALLED sandbox:
#   cmake -S . -B build -DCMAKE_PREFIX_PATH=<hierarch prefix>
cmake_minimum_required(VERSION 3.25)
project(simulate_my_robot LANGUAGES CXX)

find_package(hierarch REQUIRED COMPONENTS sandbox)
add_executable(simulate_my_robot simulate_my_robot.cpp)
target_link_libraries(simulate_my_robot PRIVATE hierarch::sandbox)
