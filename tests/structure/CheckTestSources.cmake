# Test sources write only into the running test's own folder
# (tests/support/test_output.hpp): no shared temporary or build-tree paths.
#   cmake -DROOT=<tests folder> -P CheckTestSources.cmake
# Allowed: the helper itself, and the fuzz harness's scratch file, which the
# libFuzzer binaries use outside GoogleTest and which is named by process id.
cmake_minimum_required(VERSION 3.25)  # policies of a -P script: IN_LIST and the like
set(allowed support/test_output.hpp fuzz/fuzz_scratch_file.cpp)
file(GLOB_RECURSE sources RELATIVE ${ROOT} ${ROOT}/*.cpp ${ROOT}/*.hpp)
set(bad "")
foreach(source IN LISTS sources)
  if(source IN_LIST allowed)
    continue()
  endif()
  file(STRINGS ${ROOT}/${source} lines REGEX "temp_directory_path|TempDir\\(|HANDLOCO_BINARY_DIR|HANDLOCO_TEST_WORK_DIR")
  foreach(line IN LISTS lines)
    string(STRIP "${line}" line)
    string(APPEND bad "  ${source}: ${line}\n")
  endforeach()
endforeach()
if(bad)
  message(FATAL_ERROR "test sources that write outside the test's own folder (use handloco::test::output_dir()):\n${bad}")
endif()
list(LENGTH sources n)
message(STATUS "${n} test sources, each writing only into its own test's folder")
