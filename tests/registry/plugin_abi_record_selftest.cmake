# Self-test of cmake/PluginAbiRecord.cmake on a scratch copy of the SDK headers
# (SOURCE_DIR, SCRATCH_DIR given by ctest): a comment-only edit keeps the
# record valid, a declaration added to task.hpp makes the check fail and say how
# to update, and an update without an ABI bump is refused.
set(script "${SOURCE_DIR}/cmake/PluginAbiRecord.cmake")
file(REMOVE_RECURSE "${SCRATCH_DIR}")
file(COPY "${SOURCE_DIR}/sdk/include/" DESTINATION "${SCRATCH_DIR}/include")
file(COPY "${SOURCE_DIR}/cmake/plugin_abi_record.txt" DESTINATION "${SCRATCH_DIR}")
set(args -DINCLUDE_DIR=${SCRATCH_DIR}/include -DRECORD=${SCRATCH_DIR}/plugin_abi_record.txt)

function(run_record expect_success expect_text)
  execute_process(COMMAND ${CMAKE_COMMAND} ${args} ${ARGN} -P ${script}
                  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(expect_success AND NOT rc EQUAL 0)
    message(FATAL_ERROR "expected success, got ${rc}:\n${out}${err}")
  elseif(NOT expect_success AND rc EQUAL 0)
    message(FATAL_ERROR "expected a failure, got success:\n${out}${err}")
  endif()
  string(FIND "${out}${err}" "${expect_text}" at)
  if(at EQUAL -1)
    message(FATAL_ERROR "expected '${expect_text}' in:\n${out}${err}")
  endif()
endfunction()

set(task "${SCRATCH_DIR}/include/hierarch/problem/task.hpp")
run_record(TRUE "up to date")
file(APPEND "${task}" "// a comment only\n")
run_record(TRUE "up to date")
file(APPEND "${task}" "namespace hierarch { struct AddedForTheSelfTest { int x; }; }\n")
run_record(FALSE "bump HIERARCH_PLUGIN_ABI_VERSION")
run_record(FALSE "cmake -DUPDATE=ON -P cmake/PluginAbiRecord.cmake")
run_record(FALSE "still" -DUPDATE=ON)                 # no bump: refused
run_record(TRUE "wrote ABI" -DUPDATE=ON -DKEEP_ABI=ON)  # explicitly kept
run_record(TRUE "up to date")
message(STATUS "plugin ABI record self-test passed")
