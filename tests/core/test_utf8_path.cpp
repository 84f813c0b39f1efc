// Paths whose names are not ASCII: made from UTF-8 text, they name the same file on every
// platform, and the writers and readers that take them work there (handloco/io/utf8_path.hpp).

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "handloco/io/atomic_file.hpp"
#include "handloco/io/capture_reader.hpp"
#include "handloco/io/capture_writer.hpp"
#include "handloco/io/input_error.hpp"
#include "handloco/io/utf8_path.hpp"
#include "support/test_output.hpp"

namespace handloco {
namespace {

// "café-手" and "ünïcødé" in UTF-8, written as bytes so the test does not depend on the
// compiler's source and execution character sets.
const std::string kCafeHand = "caf\xC3\xA9-\xE6\x89\x8B";
const std::string kUnicode = "\xC3\xBCn\xC3\xAF" "c\xC3\xB8" "d\xC3\xA9";

std::vector<std::string> names_in(const std::filesystem::path& dir) {
  std::vector<std::string> names;
  for (const auto& entry : std::filesystem::directory_iterator(dir)) names.push_back(utf8_of(entry.path().filename()));
  return names;
}

TEST(Utf8Path, TextGoesThereAndBackUnchanged) {
  for (const std::string& text : {std::string("plain.csv"), kCafeHand, kUnicode + "/" + kCafeHand + ".json"}) {
    EXPECT_EQ(utf8_of(path_from_utf8(text)), text);
  }
  EXPECT_EQ(path_from_utf8(kUnicode + "/" + kCafeHand).filename(), path_from_utf8(kCafeHand));
}

TEST(Utf8Path, AFileMadeFromUtf8TextIsListedUnderThatName) {
  const auto dir = test::output_dir();
  const auto folder = dir / path_from_utf8(kUnicode);
  std::filesystem::create_directories(folder);
  { std::ofstream(folder / path_from_utf8(kCafeHand + ".txt"), std::ios::binary) << "x"; }
  EXPECT_EQ(names_in(dir), std::vector<std::string>{kUnicode});
  EXPECT_EQ(names_in(folder), std::vector<std::string>{kCafeHand + ".txt"});
}

TEST(Utf8Path, AtomicOutputsAndCapturesWorkUnderSuchNames) {
  const auto folder = test::output_dir() / path_from_utf8(kUnicode);
  std::filesystem::create_directories(folder);
  write_file_atomically(folder / path_from_utf8(kCafeHand + ".json"), "{}");
  EXPECT_EQ(names_in(folder), std::vector<std::string>{kCafeHand + ".json"});  // no temporary left beside it

  const auto capture = folder / path_from_utf8(kCafeHand + ".capture.csv");
  CaptureRow row;
  row.frame.t_ns = 7;
  write_capture(capture, CaptureMetadata{}, std::vector<CaptureRow>{row});
  CaptureReader reader(capture);
  CaptureRow back;
  ASSERT_TRUE(reader.next(back));
  EXPECT_EQ(back.frame.t_ns, 7);
  EXPECT_FALSE(reader.next(back));
  try {
    CaptureReader missing(folder / path_from_utf8(kCafeHand + "-missing.capture.csv"));
    ADD_FAILURE() << "expected an InputError";
  } catch (const InputError& e) {
    // The message names the file as the user wrote it: UTF-8 (the separator is the platform's).
    const std::string message = e.what();
    EXPECT_NE(message.find(kUnicode), std::string::npos) << message;
    EXPECT_NE(message.find(kCafeHand + "-missing.capture.csv"), std::string::npos) << message;
  }
}

}  // namespace
}  // namespace handloco
