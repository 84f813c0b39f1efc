# Test cases that run a program and check what a user would see, and the rule
# that keeps tests apart when ctest runs them side by side (-j): every test
# writes only into its own folder, ${HANDLOCO_TEST_OUTPUT_ROOT}/<test name>
# (GoogleTest cases: tests/support/test_output.hpp). A test that needs another
# test's output requires that test's CTest fixture and only reads its folder.
# Inputs written at configure time live under ${HANDLOCO_TEST_INPUT_ROOT}.
# structure.tests_own_their_outputs checks every registered test's command line.

set(HANDLOCO_TEST_OUTPUT_ROOT ${PROJECT_BINARY_DIR}/test-output)
set(HANDLOCO_TEST_INPUT_ROOT ${PROJECT_BINARY_DIR}/test-inputs)
set(HANDLOCO_EXPECT_RUN ${CMAKE_CURRENT_LIST_DIR}/cli/ExpectRun.cmake)
# Every test target in the including folder finds tests/support and the output root.
include_directories(${CMAKE_CURRENT_LIST_DIR})
add_compile_definitions(HANDLOCO_TEST_OUTPUT_ROOT="${HANDLOCO_TEST_OUTPUT_ROOT}")

# handloco_test_output(VAR test_name): the folder that belongs to test `test_name`.
function(handloco_test_output var test_name)
  set(${var} ${HANDLOCO_TEST_OUTPUT_ROOT}/${test_name} PARENT_SCOPE)
endfunction()

# handloco_cli_case(test_name EXIT code [STDOUT regex] [STDERR regex] [FILES f...] [ABSENT f...]
#                   [ENVIRONMENT VAR=value...] [FIXTURES fixture...] [PROGRAM path] ARGS args...)
# Runs the handloco command (or PROGRAM) with ARGS; `<out>` in ARGS and FILES stands for the
# test's own output folder, which ExpectRun.cmake empties before the run (a
# stale file cannot pass for this run's output). ABSENT: files the run must not
# leave (a failed command writes nothing half-done). FIXTURES: the fixtures the
# test requires (whose outputs it reads).
function(handloco_cli_case test_name)
  cmake_parse_arguments(C "" "EXIT;STDOUT;STDERR;PROGRAM" "FILES;ABSENT;ARGS;ENVIRONMENT;FIXTURES" ${ARGN})
  if(NOT C_PROGRAM)
    set(C_PROGRAM $<TARGET_FILE:handloco>)
  endif()
  handloco_test_output(dir ${test_name})
  list(TRANSFORM C_ARGS REPLACE "<out>" "${dir}")
  list(TRANSFORM C_FILES REPLACE "<out>" "${dir}")
  list(TRANSFORM C_ABSENT REPLACE "<out>" "${dir}")
  # Lists travel to ExpectRun.cmake joined with '|' (no path or argument here contains one).
  string(REPLACE ";" "|" joined_args "${C_ARGS}")
  string(REPLACE ";" "|" joined_files "${C_FILES}")
  string(REPLACE ";" "|" joined_absent "${C_ABSENT}")
  add_test(NAME ${test_name} COMMAND ${CMAKE_COMMAND}
    -DPROGRAM=${C_PROGRAM} "-DEMULATOR=${CMAKE_CROSSCOMPILING_EMULATOR}" -DOUT_DIR=${dir} "-DARGS=${joined_args}" -DEXPECT_EXIT=${C_EXIT}
    "-DEXPECT_STDOUT=${C_STDOUT}" "-DEXPECT_STDERR=${C_STDERR}" "-DEXPECT_FILES=${joined_files}"
    "-DEXPECT_ABSENT=${joined_absent}"
    -P ${HANDLOCO_EXPECT_RUN})
  if(C_ENVIRONMENT)
    set_tests_properties(${test_name} PROPERTIES ENVIRONMENT "${C_ENVIRONMENT}")
  endif()
  if(C_FIXTURES)
    set_tests_properties(${test_name} PROPERTIES FIXTURES_REQUIRED "${C_FIXTURES}")
  endif()
endfunction()
