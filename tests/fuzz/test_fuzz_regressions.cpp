// Every fuzz seed and every input a fuzzer ever crashed on, replayed through
// the same entries (fuzz_entries.hpp) in the ordinary suites — core, asan,
// render — so a fixed crash stays fixed without clang or libFuzzer. An entry
// returns when the parser accepts or rejects the input with InputError;
// anything else fails the test (or the sanitizers stop it).

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <vector>

#include "fuzz_entries.hpp"

namespace {

namespace fs = std::filesystem;
using Entry = void (*)(handloco::fuzz::Bytes);

std::vector<std::uint8_t> read_bytes(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// Replays seeds/<name>/* and regressions/<name>/*; returns how many inputs ran.
std::size_t replay(const std::string& name, Entry entry) {
  const fs::path root = fs::path(HANDLOCO_SOURCE_DIR) / "tests" / "fuzz";
  std::size_t inputs = 0;
  for (const char* folder : {"seeds", "regressions"}) {
    const fs::path dir = root / folder / name;
    if (!fs::is_directory(dir)) continue;
    for (const auto& file : fs::directory_iterator(dir)) {
      if (!file.is_regular_file() || file.path().filename() == ".keep") continue;
      SCOPED_TRACE(file.path().string());
      const std::vector<std::uint8_t> bytes = read_bytes(file.path());
      EXPECT_NO_THROW(entry(handloco::fuzz::Bytes(bytes.data(), bytes.size())));
      ++inputs;
    }
  }
  return inputs;
}

}  // namespace

#ifndef HANDLOCO_FUZZ_CLOUD
TEST(FuzzRegressions, CaptureReader) { EXPECT_GE(replay("capture_reader", handloco::fuzz::capture_reader), 2u); }
TEST(FuzzRegressions, ModelFile) { EXPECT_GE(replay("model_file", handloco::fuzz::model_file), 1u); }
TEST(FuzzRegressions, ConfigFile) { EXPECT_GE(replay("config_file", handloco::fuzz::config_file), 1u); }
#else
TEST(FuzzRegressions, PlyLoader) { EXPECT_GE(replay("ply_loader", handloco::fuzz::ply_loader), 3u); }
TEST(FuzzRegressions, PcdLoader) { EXPECT_GE(replay("pcd_loader", handloco::fuzz::pcd_loader), 4u); }
#endif
