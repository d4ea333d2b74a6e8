# The Python bindings: `import hierarch` (docs/python.md).
#
#   build tree:  <build>/python/hierarch/        PYTHONPATH=<build>/python
#   installed:   <prefix>/${HIERARCH_PYTHON_INSTALL_DIR}/hierarch/
#                (default lib/python3.X/site-packages; PYTHONPATH=<prefix>/lib/python3.X/site-packages)
#
# pybind11 and numpy come from Debian (pybind11-dev, python3-dev, python3-numpy).
# The interpreter is Debian's /usr/bin/python3 when it exists (a pyenv python
# on PATH has no numpy); pass -DPython_EXECUTABLE=... to choose another.
# Without pybind11, the Python headers or numpy the bindings are skipped.
if(NOT DEFINED Python_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "The Python the bindings are built for")
endif()
find_package(Python 3.8 COMPONENTS Interpreter Development.Module NumPy)
if(NOT Python_FOUND OR NOT Python_NumPy_FOUND)
  message(STATUS "Python bindings: skipped (no Python ${Python_EXECUTABLE} with its headers and numpy; "
                 "Debian: python3-dev python3-numpy)")
  return()
endif()
set(PYBIND11_FINDPYTHON ON)
find_package(pybind11 2.6 CONFIG QUIET)
if(NOT pybind11_FOUND)
  message(STATUS "Python bindings: skipped (pybind11 not found; Debian: pybind11-dev)")
  return()
endif()
message(STATUS "Python bindings: ${Python_EXECUTABLE} (${Python_VERSION}), pybind11 ${pybind11_VERSION}")

set(HIERARCH_PYTHON_EXECUTABLE ${Python_EXECUTABLE} CACHE INTERNAL "The Python of the bindings (tests run it)")
set(HIERARCH_PYTHON_VERSION ${Python_VERSION} CACHE INTERNAL "Its version")
set(HIERARCH_PYTHON_BUILD_DIR ${PROJECT_BINARY_DIR}/python CACHE INTERNAL "PYTHONPATH of the build tree's bindings")
set(HIERARCH_PYTHON_INSTALL_DIR lib/python${Python_VERSION_MAJOR}.${Python_VERSION_MINOR}/site-packages
    CACHE STRING "Where `cmake --install` puts the hierarch Python package, relative to the prefix")

# The package's pure-Python files, copied beside the extension modules.
set(package_dir ${HIERARCH_PYTHON_BUILD_DIR}/hierarch)
foreach(file __init__.py sandbox.py)
  configure_file(hierarch/${file} ${package_dir}/${file} COPYONLY)
endforeach()

# hierarch_python_module(name sources...): an extension module of the package,
# in <build>/python/hierarch; installed beside the package's Python files, it
# finds libhierarch.so three directories up (<prefix>/lib).
function(hierarch_python_module name)
  pybind11_add_module(${name} MODULE NO_EXTRAS ${ARGN})  # NO_EXTRAS: no LTO (slow links on a small machine)
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
  target_link_libraries(${name} PRIVATE hierarch hierarch_warnings Python::NumPy)
  set_target_properties(${name} PROPERTIES
    LIBRARY_OUTPUT_DIRECTORY ${package_dir}
    INSTALL_RPATH "$ORIGIN/../../..")
  install(TARGETS ${name} LIBRARY DESTINATION ${HIERARCH_PYTHON_INSTALL_DIR}/hierarch)
endfunction()

hierarch_python_module(_hierarch
  src/module.cpp
  src/array_views.cpp
  src/argument_checks.cpp
  src/errors_binding.cpp
  src/model_binding.cpp
  src/data_binding.cpp
  src/algorithms_binding.cpp
  src/python_yaml.cpp
  src/robot_state_binding.cpp
  src/command_binding.cpp
  src/controller_binding.cpp
  src/task_handle_binding.cpp
  src/registry_binding.cpp)
# The plugins the registry loads when Python builds a controller.
add_dependencies(_hierarch hierarch_plugin_tasks hierarch_plugin_constraints hierarch_plugin_solver_weighted
  hierarch_plugin_solver_hqp hierarch_plugin_solver_ghc hierarch_plugin_solver_ghc_quasistatic
  hierarch_plugin_solver_tsid hierarch_plugin_qp_ipopt hierarch_plugin_qp_nlopt)

if(HIERARCH_BUILD_SANDBOX)
  hierarch_python_module(_sandbox src/sandbox_module.cpp src/argument_checks.cpp src/array_views.cpp)
  target_link_libraries(_sandbox PRIVATE hierarch_sandbox)
endif()

install(FILES hierarch/__init__.py hierarch/sandbox.py
  DESTINATION ${HIERARCH_PYTHON_INSTALL_DIR}/hierarch)
