# Installation of the SDK as a CMake package, for programs and out-of-tree
# plugins built against an installed Hierarch:
#
#   cmake --install build --prefix P
#
#   P/lib/libhierarch.so*                      the SDK
#   P/include/hierarch/**                      its public headers (sdk/include/hierarch)
#   P/lib/hierarch/plugins/hierarch-plugin-*.so  the in-tree plugins (hierarch_add_plugin)
#   P/lib/cmake/hierarch/hierarchConfig.cmake  find_package(hierarch), from cmake/hierarchConfig.cmake.in
#   P/lib/cmake/hierarch/hierarchConfigVersion.cmake
#   P/lib/cmake/hierarch/hierarchTargets*.cmake  the exported target hierarch::hierarch
#   P/lib/cmake/hierarch/HierarchPlugin.cmake  hierarch_add_plugin() for out-of-tree plugins
#
# and, with HIERARCH_BUILD_SANDBOX (sandbox/CMakeLists.txt):
#   P/lib/libhierarch_sandbox.so*              the Bullet sandbox
#   P/include/hierarch/sandbox/**              its headers
#   P/lib/cmake/hierarch/hierarchSandboxTargets*.cmake  the exported target hierarch::sandbox
#
# The package is relocatable: nothing in it depends on CMAKE_INSTALL_PREFIX.
# Included by the top-level CMakeLists.txt once the `hierarch` target exists.
include_guard(GLOBAL)
include(CMakePackageConfigHelpers)

# Plain "lib", not GNUInstallDirs' multiarch directory: the registry looks for
# plugins in <directory of libhierarch.so>/hierarch/plugins.
set(HIERARCH_INSTALL_LIB_DIR lib)
set(HIERARCH_INSTALL_INCLUDE_DIR include)
set(HIERARCH_INSTALL_PLUGIN_DIR ${HIERARCH_INSTALL_LIB_DIR}/hierarch/plugins)
set(HIERARCH_INSTALL_CMAKE_DIR ${HIERARCH_INSTALL_LIB_DIR}/cmake/hierarch)
set(HIERARCH_EIGEN3_MIN_VERSION 3.4)

# The plugin ABI number, read from the header that defines it.
file(STRINGS ${PROJECT_SOURCE_DIR}/sdk/include/hierarch/registry/plugin_api.hpp _hierarch_abi_line
     REGEX "^#define HIERARCH_PLUGIN_ABI_VERSION [0-9]+")
string(REGEX REPLACE "^#define HIERARCH_PLUGIN_ABI_VERSION ([0-9]+).*" "\\1" HIERARCH_PLUGIN_ABI_VERSION
       "${_hierarch_abi_line}")
if(NOT HIERARCH_PLUGIN_ABI_VERSION MATCHES "^[0-9]+$")
  message(FATAL_ERROR "cannot read HIERARCH_PLUGIN_ABI_VERSION from sdk/include/hierarch/registry/plugin_api.hpp")
endif()

install(TARGETS hierarch EXPORT hierarchTargets
  LIBRARY DESTINATION ${HIERARCH_INSTALL_LIB_DIR}
  ARCHIVE DESTINATION ${HIERARCH_INSTALL_LIB_DIR}
  RUNTIME DESTINATION bin)
# The whole public header tree, as it is at install time.
install(DIRECTORY ${PROJECT_SOURCE_DIR}/sdk/include/hierarch
  DESTINATION ${HIERARCH_INSTALL_INCLUDE_DIR}
  FILES_MATCHING PATTERN "*.hpp" PATTERN "*.h")

install(EXPORT hierarchTargets
  NAMESPACE hierarch::
  FILE hierarchTargets.cmake
  DESTINATION ${HIERARCH_INSTALL_CMAKE_DIR})

configure_package_config_file(
  ${PROJECT_SOURCE_DIR}/cmake/hierarchConfig.cmake.in
  ${PROJECT_BINARY_DIR}/cmake/hierarchConfig.cmake
  INSTALL_DESTINATION ${HIERARCH_INSTALL_CMAKE_DIR}
  PATH_VARS HIERARCH_INSTALL_INCLUDE_DIR HIERARCH_INSTALL_PLUGIN_DIR)

# 0.x releases promise nothing across minor versions.
write_basic_package_version_file(
  ${PROJECT_BINARY_DIR}/cmake/hierarchConfigVersion.cmake
  VERSION ${PROJECT_VERSION}
  COMPATIBILITY SameMinorVersion)

install(FILES
  ${PROJECT_BINARY_DIR}/cmake/hierarchConfig.cmake
  ${PROJECT_BINARY_DIR}/cmake/hierarchConfigVersion.cmake
  ${PROJECT_SOURCE_DIR}/cmake/HierarchPlugin.cmake
  DESTINATION ${HIERARCH_INSTALL_CMAKE_DIR})
