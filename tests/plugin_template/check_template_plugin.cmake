# cmake -DHIERARCH_BUILD_DIR=... -DHIERARCH_SOURCE_DIR=... -DTEMPLATE_SOURCE_DIR=...
#       -DPREFIX=... -DTEMPLATE_BUILD_DIR=... [-DGENERATOR=...] [-DCXX_COMPILER=...]
#       [-DBUILD_CONFIG=...] -P check_template_plugin.cmake
#
# Installs the Hierarch build HIERARCH_BUILD_DIR to the scratch prefix PREFIX,
# checks the installed layout, then configures and builds the plugin template
# against that prefix only, into TEMPLATE_BUILD_DIR. Fails (non-zero exit) with
# the tools' output on any problem. Both directories are wiped first.
cmake_minimum_required(VERSION 3.25)

include(${CMAKE_CURRENT_LIST_DIR}/../support/against_installed_prefix.cmake)
require_variables(check_template_plugin.cmake HIERARCH_BUILD_DIR HIERARCH_SOURCE_DIR TEMPLATE_SOURCE_DIR PREFIX
                  TEMPLATE_BUILD_DIR)
if(NOT BUILD_CONFIG)
  set(BUILD_CONFIG Release)
endif()

function(expect_file path)
  if(NOT EXISTS "${path}")
    message(FATAL_ERROR "missing after install: ${path}")
  endif()
endfunction()

file(REMOVE_RECURSE "${PREFIX}" "${TEMPLATE_BUILD_DIR}")

# --- 1. Install the SDK ------------------------------------------------------
run("install ${HIERARCH_BUILD_DIR} to ${PREFIX}"
    ${CMAKE_COMMAND} --install "${HIERARCH_BUILD_DIR}" --prefix "${PREFIX}" --config "${BUILD_CONFIG}")

file(GLOB libraries "${PREFIX}/lib/libhierarch.so*")
if(NOT libraries)
  message(FATAL_ERROR "no libhierarch.so in ${PREFIX}/lib")
endif()
foreach(f
    include/hierarch/registry/plugin_api.hpp
    include/hierarch/registry/plugin_registry.hpp
    include/hierarch/problem/task.hpp
    include/hierarch/config/config_node.hpp
    include/hierarch/model/model.hpp
    lib/cmake/hierarch/hierarchConfig.cmake
    lib/cmake/hierarch/hierarchConfigVersion.cmake
    lib/cmake/hierarch/hierarchTargets.cmake
    lib/cmake/hierarch/HierarchPlugin.cmake
    lib/hierarch/plugins/hierarch-plugin-tasks.so)
  expect_file("${PREFIX}/${f}")
endforeach()
# Every public header of the source tree is installed.
file(GLOB_RECURSE headers RELATIVE "${HIERARCH_SOURCE_DIR}/sdk/include" "${HIERARCH_SOURCE_DIR}/sdk/include/hierarch/*.hpp")
foreach(h ${headers})
  expect_file("${PREFIX}/include/${h}")
endforeach()
# Nothing but plugins in the plugin directory, and no test plugin installed.
file(GLOB installed_plugins RELATIVE "${PREFIX}/lib/hierarch/plugins" "${PREFIX}/lib/hierarch/plugins/*")
foreach(p ${installed_plugins})
  if(NOT p MATCHES "^hierarch-plugin-.*\\.so$" OR p MATCHES "^hierarch-plugin-test-")
    message(FATAL_ERROR "unexpected file in ${PREFIX}/lib/hierarch/plugins: ${p}")
  endif()
endforeach()

# --- 2. Configure the template against the installed package only -------------
set(configure_args
  -S "${TEMPLATE_SOURCE_DIR}" -B "${TEMPLATE_BUILD_DIR}"
  "-DCMAKE_PREFIX_PATH=${PREFIX}"
  "-DCMAKE_BUILD_TYPE=${BUILD_CONFIG}"
  -DCMAKE_FIND_USE_PACKAGE_REGISTRY=OFF
  -DCMAKE_EXPORT_COMPILE_COMMANDS=ON
  # The template must stay clean under its own -Wall -Wextra -Wpedantic.
  -DCMAKE_CXX_FLAGS=-Werror)
if(GENERATOR)
  list(APPEND configure_args -G "${GENERATOR}")
endif()
if(CXX_COMPILER)
  list(APPEND configure_args "-DCMAKE_CXX_COMPILER=${CXX_COMPILER}")
endif()
run("configure the template" ${CMAKE_COMMAND} ${configure_args})
# The template prints what hierarchConfig.cmake reported.
if(NOT last_output MATCHES "Hierarch [0-9.]+ from ([^\n]*) \\(plugin ABI [0-9]+\\)")
  message(FATAL_ERROR "the template's configure step did not report the Hierarch package:\n${last_output}")
endif()
file(REAL_PATH "${CMAKE_MATCH_1}" reported_prefix)
file(REAL_PATH "${PREFIX}" expected_prefix)
if(NOT reported_prefix STREQUAL expected_prefix)
  message(FATAL_ERROR "hierarchConfig.cmake set HIERARCH_INSTALL_PREFIX to '${CMAKE_MATCH_1}', expected ${PREFIX}")
endif()

# It found the package in the prefix, not the build or source tree.
file(STRINGS "${TEMPLATE_BUILD_DIR}/CMakeCache.txt" hierarch_dir REGEX "^hierarch_DIR:")
string(REGEX REPLACE "^hierarch_DIR:[A-Z]+=" "" hierarch_dir "${hierarch_dir}")
file(REAL_PATH "${PREFIX}/lib/cmake/hierarch" expected_dir)
file(REAL_PATH "${hierarch_dir}" found_dir)
if(NOT found_dir STREQUAL expected_dir)
  message(FATAL_ERROR "the template found hierarch in '${hierarch_dir}', expected ${expected_dir}")
endif()

# --- 3. Build it -------------------------------------------------------------
run("build the template" ${CMAKE_COMMAND} --build "${TEMPLATE_BUILD_DIR}" --config "${BUILD_CONFIG}" --parallel 2)

set(plugin "${TEMPLATE_BUILD_DIR}/hierarch-plugin-my-tasks.so")
if(NOT EXISTS "${plugin}")
  message(FATAL_ERROR "the template build made no ${plugin}")
endif()
# Its sources were compiled with the installed headers, never the source tree's.
file(READ "${TEMPLATE_BUILD_DIR}/compile_commands.json" commands)
string(FIND "${commands}" "${HIERARCH_SOURCE_DIR}/sdk/include" source_include)
if(NOT source_include EQUAL -1)
  message(FATAL_ERROR "the template was compiled against ${HIERARCH_SOURCE_DIR}/sdk/include, not the install")
endif()
string(FIND "${commands}" "${PREFIX}/include" prefix_include)
if(prefix_include EQUAL -1)
  message(FATAL_ERROR "the template was not compiled against ${PREFIX}/include:\n${commands}")
endif()
message(STATUS "built ${plugin}")
