# The sandbox as an installed library: an application (consumer/) finds
# hierarch::sandbox with find_package(hierarch COMPONENTS sandbox) in the
# prefix the template_plugin_build fixture installed this build to
# (tests/plugin_template), builds against it and simulates a robot.
add_test(NAME sandbox_consumer_build
  COMMAND ${CMAKE_COMMAND}
    -DPREFIX=${HIERARCH_TEST_INSTALL_PREFIX}
    -DHIERARCH_SOURCE_DIR=${PROJECT_SOURCE_DIR}
    -DHAS_REPLAY=${HIERARCH_HAS_REPLAY}
    -DCONSUMER_SOURCE_DIR=${CMAKE_CURRENT_SOURCE_DIR}/consumer
    -DCONSUMER_BUILD_DIR=${CMAKE_CURRENT_BINARY_DIR}/consumer
    -DURDF=${PROJECT_SOURCE_DIR}/sandbox/models/kuka_lwr4.urdf
    "-DGENERATOR=${CMAKE_GENERATOR}"
    -DCXX_COMPILER=${CMAKE_CXX_COMPILER}
    -DBUILD_CONFIG=$<CONFIG>
    -P ${CMAKE_CURRENT_SOURCE_DIR}/check_sandbox_consumer.cmake)
set_tests_properties(sandbox_consumer_build PROPERTIES
  FIXTURES_REQUIRED hierarch_template_plugin
  TIMEOUT 240)
