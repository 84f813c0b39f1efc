#pragma once
// Access to ../shared (real recordings) from tests: absent -> the test is skipped, not failed.

#include <gtest/gtest.h>

#include <filesystem>
#include <string>

namespace handloco::test {

// The 14 real Quest hand poses with joint orientations (../shared/README.md), relative to ../shared.
inline constexpr const char* kQuestPoses = "data/hands/quest_handywork/poses.capture.csv";

inline std::filesystem::path shared_path(const std::string& relative) {
  return std::filesystem::path(HANDLOCO_SHARED_DIR) / relative;
}

}  // namespace handloco::test

// Skips the current test with a message when ../shared/<relative> does not exist.
#define HANDLOCO_REQUIRE_SHARED(relative)                                                   \
  do {                                                                                      \
    if (!std::filesystem::exists(::handloco::test::shared_path(relative))) {                \
      GTEST_SKIP() << "../shared/" << (relative) << " not found: real-data test skipped"; \
    }                                                                                       \
  } while (0)
