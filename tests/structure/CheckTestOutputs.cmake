# Lists every registered test (ctest --show-only=json-v1) and runs CHECKER on
# the list: no test may name a path in the build tree outside its own output
# folder, its fixtures' folders, test-inputs/ or a built program (tests/TestCases.cmake).
#   cmake -DCTEST=... -DCHECKER=... -DBINARY_DIR=... -DOUT_DIR=... -P CheckTestOutputs.cmake
cmake_minimum_required(VERSION 3.25)  # policies of a -P script: IN_LIST and the like
file(REMOVE_RECURSE "${OUT_DIR}")
file(MAKE_DIRECTORY "${OUT_DIR}")
execute_process(COMMAND ${CTEST} --show-only=json-v1 --test-dir ${BINARY_DIR}
  OUTPUT_FILE ${OUT_DIR}/tests.json RESULT_VARIABLE rc ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "ctest --show-only failed (${rc}): ${err}")
endif()
execute_process(COMMAND ${CHECKER} ${OUT_DIR}/tests.json ${BINARY_DIR} RESULT_VARIABLE rc OUTPUT_VARIABLE out)
message("${out}")
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "tests that may share an output path (exit ${rc}); see tests/TestCases.cmake for the rule")
endif()
