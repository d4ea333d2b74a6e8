# The Python bindings' tests: pytest (Debian's python3-pytest) on the build
# tree's package (PYTHONPATH=<build>/python), one ctest per file, label
# `python`. Run them alone with `ctest -L python`.
set(HIERARCH_PYTEST_ENVIRONMENT
  "PYTHONPATH=${HIERARCH_PYTHON_BUILD_DIR}:${CMAKE_CURRENT_BINARY_DIR}"
  "PYTHONDONTWRITEBYTECODE=1"
  "HIERARCH_SOURCE_DIR=${PROJECT_SOURCE_DIR}"
  "HIERARCH_CLI=$<TARGET_FILE:hierarch_cli>")

# hierarch_pytest(name file [ENVIRONMENT var=value...] [PROPERTIES prop value...])
function(hierarch_pytest name file)
  cmake_parse_arguments(PYTEST "" "" "ENVIRONMENT;PROPERTIES" ${ARGN})
  add_test(NAME ${name}
    COMMAND ${HIERARCH_PYTHON_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/${file}
    WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
  set(environment ${HIERARCH_PYTEST_ENVIRONMENT} ${PYTEST_ENVIRONMENT})
  set_tests_properties(${name} PROPERTIES LABELS python TIMEOUT 300 ENVIRONMENT "${environment}" ${PYTEST_PROPERTIES})
endfunction()

hierarch_pytest(python_model test_model.py)
hierarch_pytest(python_controller test_controller.py)
hierarch_pytest(python_registry test_registry.py)
hierarch_pytest(python_frames_and_mimic test_frames_and_mimic.py)
if(HIERARCH_BUILD_SANDBOX)
  hierarch_pytest(python_sandbox test_sandbox.py)
  hierarch_pytest(python_k1_example test_k1_example.py)
  hierarch_pytest(python_single_push_limits test_single_push_limits.py)
  hierarch_pytest(python_push_stance_errors test_push_stance_errors.py)
endif()

# Allocations of a Python control loop: the counter (tests/support) as a
# preloaded shared library, read through a test-only module. (Imported
# targets are per directory: find the Python python/ found again.)
find_package(Python ${HIERARCH_PYTHON_VERSION} EXACT REQUIRED COMPONENTS Interpreter Development.Module)
set(PYBIND11_FINDPYTHON ON)
find_package(pybind11 CONFIG REQUIRED)
add_library(hierarch_allocation_counter_preload SHARED ${PROJECT_SOURCE_DIR}/tests/support/allocation_counter.cpp)
target_include_directories(hierarch_allocation_counter_preload PUBLIC ${PROJECT_SOURCE_DIR}/tests)
pybind11_add_module(_allocation_counter MODULE NO_EXTRAS allocation_counter_module.cpp)
target_include_directories(_allocation_counter PRIVATE ${PROJECT_SOURCE_DIR}/python/src)
target_link_libraries(_allocation_counter PRIVATE hierarch hierarch_allocation_counter_preload)
set_target_properties(_allocation_counter PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
hierarch_pytest(python_no_allocation test_no_allocation.py
  ENVIRONMENT "LD_PRELOAD=$<TARGET_FILE:hierarch_allocation_counter_preload>")

# The package installed to the prefix the template_plugin_build fixture
# installs this build to (tests/plugin_template), imported from there alone.
hierarch_pytest(python_installed_prefix test_installed_prefix.py
  ENVIRONMENT "HIERARCH_INSTALLED_PYTHONPATH=${HIERARCH_TEST_INSTALL_PREFIX}/${HIERARCH_PYTHON_INSTALL_DIR}"
              "HIERARCH_INSTALL_PREFIX=${HIERARCH_TEST_INSTALL_PREFIX}"
  PROPERTIES FIXTURES_REQUIRED hierarch_template_plugin)
