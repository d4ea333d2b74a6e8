# Registry error handling, against small plugin libraries built only for this
# test. They go to <build>/tests/registry/test_plugins, never to the plugin
# directories the registry searches, and are not installed; the test gets
# their paths as compile definitions.
set(HIERARCH_TEST_PLUGIN_DIR ${CMAKE_CURRENT_BINARY_DIR}/test_plugins)

# hierarch_registry_test_plugin(<file stem> <source> [definitions...])
# -> <test_plugins>/hierarch-plugin-<file stem>.so
function(hierarch_registry_test_plugin stem source)
  set(target registry_test_plugin_${stem})
  string(REPLACE "-" "_" target ${target})
  add_library(${target} MODULE ${source})
  set_target_properties(${target} PROPERTIES
    PREFIX ""
    OUTPUT_NAME hierarch-plugin-${stem}
    LIBRARY_OUTPUT_DIRECTORY ${HIERARCH_TEST_PLUGIN_DIR}
    CXX_VISIBILITY_PRESET hidden)
  target_link_libraries(${target} PRIVATE hierarch hierarch_warnings)
  target_compile_definitions(${target} PRIVATE ${ARGN})
  set(HIERARCH_REGISTRY_TEST_PLUGIN_TARGET ${target} PARENT_SCOPE)
endfunction()

# Two plugins registering the same task type "shared-task" (plus one type each).
hierarch_registry_test_plugin(test-dup-a test_plugins/duplicate_plugin.cpp TEST_PLUGIN_LABEL="a")
set(dup_a ${HIERARCH_REGISTRY_TEST_PLUGIN_TARGET})
hierarch_registry_test_plugin(test-dup-b test_plugins/duplicate_plugin.cpp TEST_PLUGIN_LABEL="b")
set(dup_b ${HIERARCH_REGISTRY_TEST_PLUGIN_TARGET})
# An entry point claiming plugin ABI 999.
hierarch_registry_test_plugin(test-abi999 test_plugins/abi999_plugin.cpp)
set(abi999 ${HIERARCH_REGISTRY_TEST_PLUGIN_TARGET})
# A shared library without hierarch_plugin_info.
hierarch_registry_test_plugin(test-no-entry test_plugins/no_entry_plugin.cpp)
set(no_entry ${HIERARCH_REGISTRY_TEST_PLUGIN_TARGET})
# An entry point returning a null HierarchPluginInfo.
hierarch_registry_test_plugin(test-null-info test_plugins/null_info_plugin.cpp)
set(null_info ${HIERARCH_REGISTRY_TEST_PLUGIN_TARGET})

# A registration function that registers one type, then throws.
hierarch_registry_test_plugin(test-throwing test_plugins/throwing_plugin.cpp)
set(throwing ${HIERARCH_REGISTRY_TEST_PLUGIN_TARGET})

hierarch_sdk_test(plugin_registry_test plugin_registry_test.cpp)
target_compile_definitions(plugin_registry_test PRIVATE
  HIERARCH_TEST_PLUGIN_DIR="${HIERARCH_TEST_PLUGIN_DIR}"
  HIERARCH_TEST_PLUGIN_DUP_A="$<TARGET_FILE:${dup_a}>"
  HIERARCH_TEST_PLUGIN_DUP_B="$<TARGET_FILE:${dup_b}>"
  HIERARCH_TEST_PLUGIN_ABI999="$<TARGET_FILE:${abi999}>"
  HIERARCH_TEST_PLUGIN_NO_ENTRY="$<TARGET_FILE:${no_entry}>"
  HIERARCH_TEST_PLUGIN_NULL_INFO="$<TARGET_FILE:${null_info}>"
  HIERARCH_TEST_PLUGIN_THROWING="$<TARGET_FILE:${throwing}>")
target_link_libraries(plugin_registry_test PRIVATE ${CMAKE_DL_LIBS})
add_dependencies(plugin_registry_test ${dup_a} ${dup_b} ${abi999} ${no_entry} ${null_info} ${throwing})

# The plugin ABI record (cmake/plugin_abi_record.txt) matches the plugin-facing
# headers; on a mismatch the message says how to bump and re-record
# (docs/plugins.md). The self-test proves the check can fail.
add_test(NAME plugin_abi_record
         COMMAND ${CMAKE_COMMAND} -P ${PROJECT_SOURCE_DIR}/cmake/PluginAbiRecord.cmake)
add_test(NAME plugin_abi_record_selftest
         COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
                 -DSCRATCH_DIR=${CMAKE_CURRENT_BINARY_DIR}/abi_record_scratch
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/plugin_abi_record_selftest.cmake)
