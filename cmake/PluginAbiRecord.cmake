# The plugin ABI record (cmake/plugin_abi_record.txt): the plugin ABI number
# (HIERARCH_PLUGIN_ABI_VERSION in plugin_api.hpp) and a SHA-256 of the
# normalised plugin-facing headers (task.hpp, constraint.hpp,
# hierarchy_solver.hpp, qp_backend.hpp, plugin_api.hpp and every SDK header
# they include, transitively). Normalised: comments dropped, runs of white
# space made one space, so documentation edits do not count as ABI changes.
#
#   cmake -P cmake/PluginAbiRecord.cmake                 check (the plugin_abi_record test)
#   cmake -DUPDATE=ON -P cmake/PluginAbiRecord.cmake     record the current ABI number and hash
#   cmake -DUPDATE=ON -DKEEP_ABI=ON -P ...               same, keeping an ABI number already
#                                                        bumped for this release (e.g. after a merge)
#
# INCLUDE_DIR (default <root>/sdk/include) and RECORD (default
# <root>/cmake/plugin_abi_record.txt) can be overridden; the self-test does.
cmake_minimum_required(VERSION 3.25)
get_filename_component(root "${CMAKE_CURRENT_LIST_DIR}/.." ABSOLUTE)
if(NOT INCLUDE_DIR)
  set(INCLUDE_DIR "${root}/sdk/include")
endif()
if(NOT RECORD)
  set(RECORD "${root}/cmake/plugin_abi_record.txt")
endif()

set(roots
  hierarch/problem/task.hpp
  hierarch/problem/constraint.hpp
  hierarch/problem/hierarchy_solver.hpp
  hierarch/qp/qp_backend.hpp
  hierarch/registry/plugin_api.hpp)

# Transitive closure over #include "hierarch/...", in a stable (sorted) order.
set(pending ${roots})
set(headers "")
while(pending)
  list(POP_FRONT pending header)
  if(header IN_LIST headers)
    continue()
  endif()
  if(NOT EXISTS "${INCLUDE_DIR}/${header}")
    message(FATAL_ERROR "plugin ABI record: ${INCLUDE_DIR}/${header} does not exist")
  endif()
  list(APPEND headers ${header})
  file(STRINGS "${INCLUDE_DIR}/${header}" includes REGEX "^[ \t]*#[ \t]*include[ \t]*\"hierarch/")
  foreach(line IN LISTS includes)
    string(REGEX REPLACE ".*\"(hierarch/[^\"]+)\".*" "\\1" included "${line}")
    list(APPEND pending ${included})
  endforeach()
endwhile()
list(SORT headers)

set(normalised "")
foreach(header IN LISTS headers)
  file(READ "${INCLUDE_DIR}/${header}" text)
  string(REGEX REPLACE "/\\*([^*]|\\*+[^*/])*\\*+/" " " text "${text}")  # /* ... */
  string(REGEX REPLACE "//[^\n]*" "" text "${text}")                    # // ...
  string(REGEX REPLACE "[ \t\r\n]+" " " text "${text}")
  string(STRIP "${text}" text)
  string(APPEND normalised "== ${header}\n${text}\n")
endforeach()
string(SHA256 hash "${normalised}")

file(STRINGS "${INCLUDE_DIR}/hierarch/registry/plugin_api.hpp" abi_line REGEX "^#define HIERARCH_PLUGIN_ABI_VERSION [0-9]+")
string(REGEX REPLACE "^#define HIERARCH_PLUGIN_ABI_VERSION ([0-9]+).*" "\\1" abi "${abi_line}")
if(NOT abi MATCHES "^[0-9]+$")
  message(FATAL_ERROR "plugin ABI record: cannot read HIERARCH_PLUGIN_ABI_VERSION from plugin_api.hpp")
endif()

set(recorded_abi "")
set(recorded_hash "")
if(EXISTS "${RECORD}")
  file(STRINGS "${RECORD}" record_lines)
  foreach(line IN LISTS record_lines)
    if(line MATCHES "^abi_version ([0-9]+)$")
      set(recorded_abi "${CMAKE_MATCH_1}")
    elseif(line MATCHES "^headers_sha256 ([0-9a-f]+)$")
      set(recorded_hash "${CMAKE_MATCH_1}")
    endif()
  endforeach()
endif()

list(JOIN headers "\n#   " header_list)
if(UPDATE)
  if(recorded_hash AND NOT recorded_hash STREQUAL hash AND abi STREQUAL recorded_abi AND NOT KEEP_ABI)
    message(FATAL_ERROR
      "plugin ABI record: the plugin-facing headers changed but HIERARCH_PLUGIN_ABI_VERSION is still ${abi}.\n"
      "Bump it in sdk/include/hierarch/registry/plugin_api.hpp and run this again; if ${abi} was already "
      "bumped for this release (e.g. two changes merged), add -DKEEP_ABI=ON.")
  endif()
  file(WRITE "${RECORD}"
    "# Plugin ABI record, checked by the plugin_abi_record test; written by\n"
    "#   cmake -DUPDATE=ON -P cmake/PluginAbiRecord.cmake\n"
    "# (docs/plugins.md, \"The plugin ABI number\"). Headers hashed:\n#   ${header_list}\n"
    "abi_version ${abi}\n"
    "headers_sha256 ${hash}\n")
  message(STATUS "plugin ABI record: wrote ABI ${abi}, headers ${hash} to ${RECORD}")
  return()
endif()

if(NOT recorded_abi STREQUAL abi OR NOT recorded_hash STREQUAL hash)
  message(FATAL_ERROR
    "plugin ABI record (${RECORD}) is out of date:\n"
    "  recorded: ABI ${recorded_abi}, headers ${recorded_hash}\n"
    "  now:      ABI ${abi}, headers ${hash}\n"
    "The plugin-facing headers (or the ABI number) changed. When the change alters a type or function a "
    "plugin sees, bump HIERARCH_PLUGIN_ABI_VERSION in sdk/include/hierarch/registry/plugin_api.hpp "
    "(plugins built before then refuse to load instead of crashing), then record it with\n"
    "  cmake -DUPDATE=ON -P cmake/PluginAbiRecord.cmake\n"
    "(add -DKEEP_ABI=ON only when the ABI number was already bumped since the last release).")
endif()
message(STATUS "plugin ABI record: ABI ${abi}, headers ${hash}: up to date")
