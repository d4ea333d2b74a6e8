# The example applications (examples/) built against the INSTALLED SDK, in the
# prefix the template_plugin_build fixture installed this build to
# (tests/plugin_template), and run: each exits non-zero when what it
# demonstrates did not happen.
add_test(NAME example_embedded_control_loop
  COMMAND ${CMAKE_COMMAND}
    -DPREFIX=${HIERARCH_TEST_INSTALL_PREFIX}
    -DHIERARCH_SOURCE_DIR=${PROJECT_SOURCE_DIR}
    -DEXAMPLE_SOURCE_DIR=${PROJECT_SOURCE_DIR}/examples/embedded_control_loop
    -DEXAMPLE_BUILD_DIR=${CMAKE_CURRENT_BINARY_DIR}/embedded_control_loop
    -DEXAMPLE=embedded_control_loop
    "-DGENERATOR=${CMAKE_GENERATOR}"
    -DCXX_COMPILER=${CMAKE_CXX_COMPILER}
    -DBUILD_CONFIG=$<CONFIG>
    -P ${CMAKE_CURRENT_SOURCE_DIR}/check_example.cmake)
set_tests_properties(example_embedded_control_loop PROPERTIES
  FIXTURES_REQUIRED hierarch_template_plugin
  PASS_REGULAR_EXPRESSION "elbow re-inserted.*failed steps: 0"
  TIMEOUT 240)
