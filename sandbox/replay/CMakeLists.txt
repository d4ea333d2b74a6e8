# The browser replay page (docs/replay.md): its modules (src/*.js) bundled
# with three.js and urdf-loader into one script, replay.js, beside the page
# template page.html, in ${PROJECT_BINARY_DIR}/replay. The sandbox inlines
# both into each run's replay.html (replay_page.cpp).
#
# The npm packages (package.json, pinned by package-lock.json) are installed
# with `npm ci` at configure time into the build tree, once per lock file.
# Without node/npm, or when `npm ci` fails (no registry), the page is skipped
# with a message: HIERARCH_HAS_REPLAY is OFF, runs write no replay.html and
# the browser tests skip.
option(HIERARCH_BUILD_REPLAY "Build the browser replay page's script (needs node and npm, and the npm registry once)" ON)

set(HIERARCH_REPLAY_ASSETS_DIR ${PROJECT_BINARY_DIR}/replay CACHE INTERNAL "the built replay page assets")
set(HIERARCH_REPLAY_INSTALL_DIR share/hierarch/replay CACHE INTERNAL "the installed replay page assets, under the prefix")
set(HIERARCH_HAS_REPLAY OFF CACHE INTERNAL "the replay page assets are built")

function(hierarch_replay_npm_ci result)
  set(${result} OFF PARENT_SCOPE)
  find_program(HIERARCH_NODE NAMES node nodejs)
  find_program(HIERARCH_NPM npm)
  if(NOT HIERARCH_NODE OR NOT HIERARCH_NPM)
    message(STATUS "hierarch: replay page skipped: node or npm not found (Debian packages nodejs, npm)")
    return()
  endif()
  file(SHA256 ${CMAKE_CURRENT_SOURCE_DIR}/package-lock.json lock_hash)
  set(stamp ${HIERARCH_REPLAY_ASSETS_DIR}/node_modules/.hierarch-npm-ci-${lock_hash})
  if(NOT EXISTS ${stamp})
    message(STATUS "hierarch: npm ci of the replay page's packages (sandbox/replay/package-lock.json)")
    file(MAKE_DIRECTORY ${HIERARCH_REPLAY_ASSETS_DIR})
    file(COPY ${CMAKE_CURRENT_SOURCE_DIR}/package.json ${CMAKE_CURRENT_SOURCE_DIR}/package-lock.json
         DESTINATION ${HIERARCH_REPLAY_ASSETS_DIR})
    execute_process(COMMAND ${HIERARCH_NPM} ci --no-audit --no-fund --loglevel=error
                    WORKING_DIRECTORY ${HIERARCH_REPLAY_ASSETS_DIR}
                    RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err TIMEOUT 900)
    if(NOT rc EQUAL 0)
      message(WARNING "hierarch: replay page skipped: 'npm ci' in ${HIERARCH_REPLAY_ASSETS_DIR} failed (${rc}; "
                      "is the npm registry reachable?):\n${err}\nConfigure again to retry, or -DHIERARCH_BUILD_REPLAY=OFF.")
      return()
    endif()
    file(TOUCH ${stamp})
  endif()
  set(${result} ON PARENT_SCOPE)
endfunction()

if(HIERARCH_BUILD_REPLAY)
  # A new lock file configures again, and so runs npm ci again.
  set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/package-lock.json)
  hierarch_replay_npm_ci(npm_ready)
  set(HIERARCH_HAS_REPLAY ${npm_ready} CACHE INTERNAL "the replay page assets are built")
endif()
if(NOT HIERARCH_HAS_REPLAY)
  return()
endif()

file(GLOB replay_modules CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.js)
set(esbuild ${HIERARCH_REPLAY_ASSETS_DIR}/node_modules/.bin/esbuild)
add_custom_command(
  OUTPUT ${HIERARCH_REPLAY_ASSETS_DIR}/replay.js
  COMMAND ${CMAKE_COMMAND} -E env NODE_PATH=${HIERARCH_REPLAY_ASSETS_DIR}/node_modules
          ${esbuild} ${CMAKE_CURRENT_SOURCE_DIR}/src/main.js --bundle --minify --format=iife --target=es2020
          --log-level=warning --outfile=${HIERARCH_REPLAY_ASSETS_DIR}/replay.js
  DEPENDS ${replay_modules} ${CMAKE_CURRENT_SOURCE_DIR}/package-lock.json
  COMMENT "Bundling the replay page's script (esbuild)")
add_custom_command(
  OUTPUT ${HIERARCH_REPLAY_ASSETS_DIR}/page.html
  COMMAND ${CMAKE_COMMAND} -E copy ${CMAKE_CURRENT_SOURCE_DIR}/page.html ${HIERARCH_REPLAY_ASSETS_DIR}/page.html
  DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/page.html)
add_custom_target(hierarch_replay_assets ALL
  DEPENDS ${HIERARCH_REPLAY_ASSETS_DIR}/replay.js ${HIERARCH_REPLAY_ASSETS_DIR}/page.html)
install(FILES ${HIERARCH_REPLAY_ASSETS_DIR}/replay.js ${HIERARCH_REPLAY_ASSETS_DIR}/page.html
        DESTINATION ${HIERARCH_REPLAY_INSTALL_DIR})
