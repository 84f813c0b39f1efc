# The Windows build against the native one: runs `handloco ARGS` with the native (Linux) program
# and with the Windows one under EMULATOR, each into its own folder under OUT_DIR, then
# COMPARE (compare_trajectories, under EMULATOR) on the two trajectory.csv files.
# ARGS use `<run>` for the output folder of each run; '|' joins the list.
string(REPLACE "|" ";" ARGS "${ARGS}")
file(REMOVE_RECURSE "${OUT_DIR}")
foreach(side IN ITEMS native windows)
  set(run_args ${ARGS})
  list(TRANSFORM run_args REPLACE "<run>" "${OUT_DIR}/${side}")
  if(side STREQUAL "native")
    set(command ${NATIVE} ${run_args})
  else()
    set(command ${EMULATOR} ${PROGRAM} ${run_args})
  endif()
  execute_process(COMMAND ${command} RESULT_VARIABLE code OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT code EQUAL 0)
    message(FATAL_ERROR "the ${side} run failed (exit ${code}): ${command}\n${out}\n${err}")
  endif()
endforeach()
execute_process(COMMAND ${EMULATOR} ${COMPARE} ${OUT_DIR}/native/trajectory.csv ${OUT_DIR}/windows/trajectory.csv
  RESULT_VARIABLE code OUTPUT_VARIABLE out ERROR_VARIABLE err)
message("${out}${err}")
if(NOT code EQUAL 0)
  message(FATAL_ERROR "the Windows trajectory is not the native one")
endif()
