# libFuzzer targets for every parser of outside files (docs/reliability.md).
# Built by the `fuzz` preset only: clang, with the whole build instrumented
# (-fsanitize=fuzzer-no-link,address,undefined, set in the top CMakeLists.txt).
# `ctest --preset fuzz` is the short smoke pass CI runs; scripts/fuzz runs one
# target for as long as asked.

include(${PROJECT_SOURCE_DIR}/tests/TestCases.cmake)  # each test's own output folder

set(HANDLOCO_FUZZ_SMOKE_SECONDS 20 CACHE STRING "seconds each fuzz target runs in the smoke pass")

add_library(handloco_fuzz_entries STATIC fuzz_core_entries.cpp fuzz_scratch_file.cpp fuzz_cloud_entries.cpp)
target_include_directories(handloco_fuzz_entries PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(handloco_fuzz_entries PUBLIC handloco::core handloco::render)
handloco_warnings(handloco_fuzz_entries)

foreach(entry capture_reader model_file config_file ply_loader pcd_loader)
  set(target fuzz_${entry})
  add_executable(${target} fuzz_main.cpp)
  target_compile_definitions(${target} PRIVATE HANDLOCO_FUZZ_ENTRY=${entry})
  target_link_libraries(${target} PRIVATE handloco_fuzz_entries)
  target_link_options(${target} PRIVATE -fsanitize=fuzzer)
  handloco_warnings(${target})
  # The smoke pass: seeds plus every saved crash, then new inputs for a few
  # seconds; a fresh corpus folder each run, so CI starts from the seeds alone.
  # (in the test's own folder: libFuzzer leaves any crash input beside the corpus).
  handloco_test_output(smoke_dir fuzz.smoke.${entry})
  set(corpus ${smoke_dir}/corpus)
  add_test(NAME fuzz.smoke.${entry}
    COMMAND ${CMAKE_COMMAND} -E env ASAN_OPTIONS=detect_leaks=1
      ${CMAKE_CURRENT_SOURCE_DIR}/run-smoke.sh $<TARGET_FILE:${target}> ${corpus}
      ${CMAKE_CURRENT_SOURCE_DIR}/seeds/${entry} ${CMAKE_CURRENT_SOURCE_DIR}/regressions/${entry}
      ${HANDLOCO_FUZZ_SMOKE_SECONDS})
  set_tests_properties(fuzz.smoke.${entry} PROPERTIES TIMEOUT 300)
endforeach()
