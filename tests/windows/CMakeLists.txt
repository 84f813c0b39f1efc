# The Windows build's own test harness: cmake/windows/wine-run, CMake's emulator for every
# Windows test. A gtest listing (build-time discovery, no second chance) that Wine ends with
# no output is tried again, up to three times; any other run is passed on as it ended.
add_executable(silent_failure silent_failure.cpp)
handloco_warnings(silent_failure)
handloco_cli_case(windows.wine_run_tries_a_silent_listing_again PROGRAM $<TARGET_FILE:silent_failure>
  ARGS <out> 2 --gtest_list_tests
  EXIT 0 STDOUT "Listed\\. +AfterRun3" STDERR "no output \\(try 2 of 3\\)")
handloco_cli_case(windows.wine_run_gives_up_on_a_listing_after_three_tries PROGRAM $<TARGET_FILE:silent_failure>
  ARGS <out> 3 --gtest_list_tests
  EXIT 1 STDERR "no output \\(try 3 of 3\\)")
handloco_cli_case(windows.wine_run_runs_anything_else_once PROGRAM $<TARGET_FILE:silent_failure>
  ARGS <out> 1
  EXIT 1 STDERR "no output \\(try 1 of 1\\)")
