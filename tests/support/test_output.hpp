#pragma once
// Each test writes only into a folder of its own: <build>/test-output/<ctest name>,
// where a GoogleTest case's ctest name is "Suite.Name" (as gtest_discover_tests
// names it). Tests run side by side under `ctest -j`, so two tests sharing a
// path would tread on each other's files; one folder per test name makes that
// impossible. The CMake-side cases follow the same rule (tests/TestCases.cmake),
// and structure.tests_own_their_outputs / structure.test_sources_use_output_dir
// keep both sides to it.

#include <gtest/gtest.h>

#include <filesystem>
#include <set>
#include <stdexcept>
#include <string>

#ifndef HANDLOCO_TEST_OUTPUT_ROOT
#error "HANDLOCO_TEST_OUTPUT_ROOT must be defined (tests/CMakeLists.txt defines it for every test target)"
#endif

namespace handloco::test {

// The running test's ctest name: "Suite.Name" ("Prefix/Suite.Name/Index" for a parameterized case).
inline std::string running_test_name() {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  if (info == nullptr) throw std::logic_error("test::output_dir() called outside a running test");
  return std::string(info->test_suite_name()) + "." + info->name();
}

// The running test's output folder. The first call in a test empties it, so a
// stale file from an earlier run can never pass for this run's output; later
// calls in the same test return it as it is.
inline std::filesystem::path output_dir() {
  static std::set<std::string> emptied;
  const std::string name = running_test_name();
  const std::filesystem::path dir = std::filesystem::path(HANDLOCO_TEST_OUTPUT_ROOT) / name;
  if (emptied.insert(name).second) std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

// A sub-folder of the running test's output folder, created (not emptied).
inline std::filesystem::path output_dir(const std::string& sub) {
  const std::filesystem::path dir = output_dir() / sub;
  std::filesystem::create_directories(dir);
  return dir;
}

}  // namespace handloco::test
