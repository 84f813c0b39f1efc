// The LZF decoder on hand-made streams: literals, overlapping back-references,
// long lengths, and every way a stream can be corrupt.

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "handloco/render/lzf.hpp"

namespace handloco::render {
namespace {

std::vector<std::byte> bytes(const std::string& s) {
  std::vector<std::byte> out;
  for (char c : s) out.push_back(static_cast<std::byte>(c));
  return out;
}

std::string text(const std::vector<std::byte>& b, std::size_t n) {
  std::string s;
  for (std::size_t i = 0; i < n; ++i) s.push_back(static_cast<char>(b[i]));
  return s;
}

LzfResult decode(const std::string& stream, std::vector<std::byte>& out) { return lzf_decompress(bytes(stream), out); }

TEST(Lzf, LiteralsAndBackReferences) {
  std::vector<std::byte> out(64);
  // "abc" literal, then back 3 length 6 (overlapping: repeats "abc" twice), then "Z".
  const LzfResult result = decode(std::string("\x02" "abc" "\x80\x02" "\x00" "Z", 8), out);
  ASSERT_TRUE(result.ok()) << result.error;
  EXPECT_EQ(text(out, result.written), "abcabcabcZ");
}

TEST(Lzf, LongBackReferenceRepeatsOneByte) {
  std::vector<std::byte> out(300);
  // "x", then length 7 + 255 + 2 = 264 at distance 1.
  const LzfResult result = decode(std::string("\x00" "x" "\xe0\xff\x00", 5), out);
  ASSERT_TRUE(result.ok()) << result.error;
  EXPECT_EQ(result.written, 265u);
  EXPECT_EQ(text(out, result.written), std::string(265, 'x'));
  EXPECT_LE(result.written, 5 * kLzfMaxExpansion);
}

TEST(Lzf, EmptyStreamIsEmptyOutput) {
  std::vector<std::byte> out(4);
  const LzfResult result = decode("", out);
  EXPECT_TRUE(result.ok());
  EXPECT_EQ(result.written, 0u);
}

TEST(Lzf, CorruptStreamsAreErrorsNotOverruns) {
  std::vector<std::byte> out(8);
  EXPECT_NE(decode(std::string("\x05" "ab", 3), out).error.find("literal run past the end of the compressed data"), std::string::npos);
  EXPECT_NE(decode(std::string("\x09" "0123456789", 11), out).error.find("past the declared uncompressed size"), std::string::npos);
  EXPECT_NE(decode(std::string("\x00" "a" "\x20\x05", 4), out).error.find("before the start of the output"), std::string::npos);
  EXPECT_NE(decode(std::string("\x00" "a" "\xe0", 3), out).error.find("length byte missing"), std::string::npos);
  EXPECT_NE(decode(std::string("\x00" "a" "\x20", 3), out).error.find("distance byte missing"), std::string::npos);
  EXPECT_NE(decode(std::string("\x00" "a" "\xe0\x10\x00", 5), out).error.find("back-reference past the declared uncompressed size"),
            std::string::npos);
}

}  // namespace
}  // namespace handloco::render
