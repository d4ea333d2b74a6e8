# The out-of-tree plugin template (plugins/template) against the INSTALLED SDK:
#
# 1. template_plugin_build (fixture setup, check_template_plugin.cmake):
#    installs this build to a scratch prefix, then configures and builds
#    plugins/template with -DCMAKE_PREFIX_PATH=<prefix>, so that it sees only
#    the installed headers, library and CMake package.
# 2. template_plugin_loader_test (requires the fixture): with
#    HIERARCH_PLUGIN_PATH=<template build dir>, creates the template's task
#    through the registry and checks its rows on the kuka arm.
set(template_work_dir ${CMAKE_CURRENT_BINARY_DIR}/work)
set(template_prefix ${HIERARCH_TEST_INSTALL_PREFIX})  # tests/CMakeLists.txt: shared with tests/installed_sandbox
set(template_build_dir ${template_work_dir}/build)

add_test(NAME template_plugin_build
  COMMAND ${CMAKE_COMMAND}
    -DHIERARCH_BUILD_DIR=${PROJECT_BINARY_DIR}
    -DHIERARCH_SOURCE_DIR=${PROJECT_SOURCE_DIR}
    -DTEMPLATE_SOURCE_DIR=${PROJECT_SOURCE_DIR}/plugins/template
    -DPREFIX=${template_prefix}
    -DTEMPLATE_BUILD_DIR=${template_build_dir}
    "-DGENERATOR=${CMAKE_GENERATOR}"
    -DCXX_COMPILER=${CMAKE_CXX_COMPILER}
    -DBUILD_CONFIG=$<CONFIG>
    -P ${CMAKE_CURRENT_SOURCE_DIR}/check_template_plugin.cmake)
set_tests_properties(template_plugin_build PROPERTIES
  FIXTURES_SETUP hierarch_template_plugin
  TIMEOUT 240)

hierarch_test(template_plugin_loader_test template_plugin_loader_test.cpp
  PROPERTIES
    FIXTURES_REQUIRED hierarch_template_plugin
    ENVIRONMENT HIERARCH_PLUGIN_PATH=${template_build_dir})
target_compile_definitions(template_plugin_loader_test PRIVATE
  HIERARCH_TEMPLATE_SOURCE_DIR="${PROJECT_SOURCE_DIR}/plugins/template"
  HIERARCH_TEMPLATE_PLUGIN_DIR="${template_build_dir}"
  HIERARCH_TEMPLATE_PREFIX="${template_prefix}")
