# The replay page in a real browser (docs/replay.md): K1 and H1, shortened,
# each page opened from file:// in headless Chromium by replay_page_test.mjs
# (playwright-core from the build tree's npm packages). Skipped (exit 77)
# without node, Chromium or the replay page's npm packages. Label `browser`.
find_program(HIERARCH_TEST_NODE NAMES node nodejs)
set(replay_test ${CMAKE_CURRENT_SOURCE_DIR}/replay_page_test.mjs)

# name scenario duration task [extra arguments]
function(hierarch_browser_test name scenario duration task)
  if(HIERARCH_TEST_NODE)
    add_test(NAME ${name} COMMAND ${HIERARCH_TEST_NODE} ${replay_test}
      --hierarch $<TARGET_FILE:hierarch_cli> --scenario ${PROJECT_SOURCE_DIR}/sandbox/scenarios/${scenario}.yaml
      --duration ${duration} --task ${task} --out ${CMAKE_CURRENT_BINARY_DIR}/${name}
      --modules ${HIERARCH_REPLAY_ASSETS_DIR}/node_modules ${ARGN})
  else()
    add_test(NAME ${name} COMMAND sh -c "echo 'SKIPPED: node not found (Debian package nodejs)'; exit 77")
  endif()
  set_tests_properties(${name} PROPERTIES LABELS browser SKIP_RETURN_CODE 77 TIMEOUT 180)
endfunction()

hierarch_browser_test(browser_replay_k1 k1_priority_switching 3 end_effector)
hierarch_browser_test(browser_replay_h1 h1_table_push_t008 3 rh_pos --screenshot ${CMAKE_CURRENT_BINARY_DIR}/replay_h1.png)
# The real iCub (meshes only: drawn from its robot_colliders and its kinematic tree); skipped without ../shared/models.
get_filename_component(shared_models ${PROJECT_SOURCE_DIR}/../shared/models ABSOLUTE)
hierarch_browser_test(browser_replay_icub_h1 icub/h1_table_push_t008 1.5 rh_pos
  --requires ${shared_models}/icub_genova04/model.urdf)
