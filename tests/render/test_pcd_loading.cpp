// PCD loading from crafted files (ascii, binary, binary_compressed; rgb and
// rgba words, padding, organised clouds with NaNs), corrupt and hostile
// headers, and the real, LZF-compressed office1.pcd from ../shared.

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <bit>
#include <charconv>
#include <limits>
#include <string>

#include "cloud_test_support.hpp"
#include "core/shared_data.hpp"
#include "handloco/render/cloud_loader.hpp"
#if HANDLOCO_HAS_PCL
#include "handloco/render/pcl_reference.hpp"
#endif

namespace handloco::render {
namespace {

using namespace test;  // cloud_test_support.hpp: crafted files, loading, failure checks

struct Header {
  std::string fields = "x y z rgb";
  std::string sizes = "4 4 4 4";
  std::string types = "F F F F";
  std::string counts = "1 1 1 1";
  std::string width = "3";
  std::string height = "1";
  std::string points = "3";
  std::string data = "binary";
};

// Lines: 1 comment, 2 VERSION, 3 FIELDS, 4 SIZE, 5 TYPE, 6 COUNT, 7 WIDTH, 8 HEIGHT, 9 VIEWPOINT, 10 POINTS, 11 DATA.
std::string pcd_header(const Header& h) {
  return "# .PCD v0.7 - Point Cloud Data file format\nVERSION 0.7\nFIELDS " + h.fields + "\nSIZE " + h.sizes + "\nTYPE " + h.types +
         "\nCOUNT " + h.counts + "\nWIDTH " + h.width + "\nHEIGHT " + h.height + "\nVIEWPOINT 0 0 0 1 0 0 0\nPOINTS " + h.points +
         "\nDATA " + h.data + "\n";
}

float colour_bits(std::uint32_t word) { return std::bit_cast<float>(word); }

// LZF made of literal runs only: valid input for any LZF decoder.
std::string lzf_literals(const std::string& data) {
  std::string out;
  for (std::size_t i = 0; i < data.size(); i += 32) {
    const std::size_t n = std::min<std::size_t>(32, data.size() - i);
    out.push_back(static_cast<char>(n - 1));
    out += data.substr(i, n);
  }
  return out;
}

std::string compressed_body(const std::string& unpacked, const std::string& packed) {
  Bytes bytes;
  bytes.put(static_cast<std::uint32_t>(packed.size())).put(static_cast<std::uint32_t>(unpacked.size())).text(packed);
  return bytes.str();
}

TEST(PcdLoading, BinaryWithPclFloatRgb) {
  Bytes body;
  // The colour word's top byte is not alpha for `rgb`: PCL leaves junk there; the loader makes points opaque.
  body.put(1.0f).put(2.0f).put(3.0f).put(colour_bits(0x7f112233u));
  body.put(kNaN).put(kNaN).put(kNaN).put(colour_bits(0u));
  body.put(-1.0f).put(0.5f).put(0.25f).put(colour_bits(0x00ff8001u));
  CloudLoadReport report;
  const PointCloud cloud = load_written("c.pcd", pcd_header({}) + body.str(), &report);
  ASSERT_EQ(cloud.size(), 2u);
  EXPECT_EQ(cloud.vertices[0], CloudVertex(1, 2, 3, 0x11, 0x22, 0x33, 255));
  EXPECT_EQ(cloud.vertices[1], CloudVertex(-1, 0.5f, 0.25f, 0xff, 0x80, 0x01, 255));
  EXPECT_EQ(report.format, "pcd");
  EXPECT_EQ(report.encoding, "binary");
  EXPECT_EQ(report.non_finite_dropped, 1u);
  EXPECT_TRUE(report.fast_path);
}

TEST(PcdLoading, BinaryRgbaWithPaddingField) {
  Header h;
  h.fields = "x y z _ rgba";
  h.sizes = "4 4 4 1 4";
  h.types = "F F F U U";
  h.counts = "1 1 1 4 1";
  h.width = h.points = "1";
  Bytes body;
  body.put(4.0f).put(5.0f).put(6.0f).put(std::uint32_t{0xdeadbeef}).put(std::uint32_t{0x80112233u});
  const PointCloud cloud = load_written("c.pcd", pcd_header(h) + body.str());
  ASSERT_EQ(cloud.size(), 1u);
  EXPECT_EQ(cloud.vertices[0], CloudVertex(4, 5, 6, 0x11, 0x22, 0x33, 0x80));
}

TEST(PcdLoading, AsciiOrganisedWithNormalsAndBothRgbSpellings) {
  Header h;
  h.fields = "x y z rgb normal_x normal_y normal_z curvature";
  h.sizes = "4 4 4 4 4 4 4 4";
  h.types = "F F F F F F F F";
  h.counts = "1 1 1 1 1 1 1 1";
  h.width = "2";
  h.height = "2";
  h.points = "4";
  h.data = "ascii";
  // Older PCL printed the rgb float itself (a denormal for opaque-less words); PCL >= 1.10 prints the word as an integer.
  char old_style[64];
  const auto end = std::to_chars(old_style, old_style + sizeof old_style, colour_bits(0x00112233u)).ptr;
  const std::string body = std::string("0.5 1.5 2.5 ") + std::string(old_style, end) + " 0 0 1 0.125\n" +
                           "\n"  // blank lines carry no point
                           "nan nan nan 0 nan nan nan nan\n"
                           "-1 -2 -3 4278255360 1 0 0 0\n"
                           "nan 1 1 0 0 0 0 0\n";
  CloudLoadReport report;
  const PointCloud cloud = load_written("a.pcd", pcd_header(h) + body, &report);
  ASSERT_EQ(cloud.size(), 2u);
  EXPECT_EQ(report.encoding, "ascii");
  EXPECT_EQ(report.non_finite_dropped, 2u);
  EXPECT_EQ(cloud.vertices[0], CloudVertex(0.5f, 1.5f, 2.5f, 0x11, 0x22, 0x33, 255));
  EXPECT_EQ(cloud.vertices[1], CloudVertex(-1, -2, -3, 0x00, 0xff, 0x00, 255));
  EXPECT_EQ(cloud.normals[0], Eigen::Vector3f(0, 0, 1));
  EXPECT_EQ(cloud.normals[1], Eigen::Vector3f(1, 0, 0));
  EXPECT_EQ(cloud.curvature[0], 0.125f);
}

TEST(PcdLoading, OldHeaderWithoutCountOrHeight) {
  const PointCloud cloud = load_written("old.pcd", "VERSION .5\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nWIDTH 2\nPOINTS 2\nDATA ascii\n1 2 3\n4 5 6");
  ASSERT_EQ(cloud.size(), 2u);
  EXPECT_EQ(cloud.vertices[1], CloudVertex(4, 5, 6, 255, 255, 255, 255));
}

TEST(PcdLoading, BinaryCompressedFieldMajorBlocks) {
  Header h;
  h.fields = "x y z _ rgb";
  h.sizes = "4 4 4 1 4";
  h.types = "F F F U F";
  h.counts = "1 1 1 4 1";
  h.data = "binary_compressed";
  // Blocks in field order, padding left out: xxx yyy zzz rgbrgbrgb.
  Bytes blocks;
  blocks.put(1.0f).put(kNaN).put(3.0f);
  blocks.put(7.0f).put(7.0f).put(7.0f);
  blocks.put(-1.0f).put(-2.0f).put(-3.0f);
  blocks.put(colour_bits(0x00010203u)).put(colour_bits(0x00040506u)).put(colour_bits(0x00070809u));
  // y's block as one literal float and a back-reference repeating it twice (distance 4, length 8).
  const std::string& raw = blocks.str();
  std::string packed = lzf_literals(raw.substr(0, 16));
  packed += std::string("\xc0\x03", 2);
  packed += lzf_literals(raw.substr(24));
  CloudLoadReport report;
  const PointCloud cloud = load_written("z.pcd", pcd_header(h) + compressed_body(raw, packed), &report);
  EXPECT_EQ(report.encoding, "binary_compressed");
  ASSERT_EQ(cloud.size(), 2u);
  EXPECT_EQ(cloud.vertices[0], CloudVertex(1, 7, -1, 1, 2, 3, 255));
  EXPECT_EQ(cloud.vertices[1], CloudVertex(3, 7, -3, 7, 8, 9, 255));
}

TEST(PcdLoading, EmptyCompressedCloud) {
  Header h;
  h.width = h.points = "0";
  h.data = "binary_compressed";
  EXPECT_TRUE(load_written("e.pcd", pcd_header(h) + compressed_body("", "")).empty());
}

// office1.pcd: a real Kinect frame saved by PCL, organised 640 x 480, LZF-compressed, NaN where depth is missing.
TEST(PcdLoading, RealOfficeFrameMatchesPcl) {
  HANDLOCO_REQUIRE_SHARED("data/clouds/office1.pcd");
  const auto path = ::handloco::test::shared_path("data/clouds/office1.pcd");
  CloudLoadReport report;
  const PointCloud cloud = load_point_cloud(path, {}, &report);
  EXPECT_EQ(report.encoding, "binary_compressed");
  EXPECT_EQ(report.declared_points, 640u * 480u);
  EXPECT_EQ(cloud.size(), 254456u);
  EXPECT_EQ(report.non_finite_dropped, 640u * 480u - 254456u);
  EXPECT_THAT(report.fields, ::testing::ElementsAre("x", "y", "z", "rgb"));

#if HANDLOCO_HAS_PCL  // the Windows build has no PCL; the Linux builds compare
  const PointCloud reference = load_point_cloud_with_pcl(path);
  EXPECT_TRUE(test::same_cloud(cloud, reference));
  // A few values as PCL reads them, spread over the frame.
  for (std::size_t i : {std::size_t{0}, cloud.size() / 3, cloud.size() / 2, cloud.size() - 1}) {
    EXPECT_EQ(cloud.vertices[i], reference.vertices[i]) << "point " << i;
  }
#endif
  // A plausible indoor frame: metres in front of the camera, not all one colour.
  const Aabb box = bounding_box(cloud);
  EXPECT_GT(box.min.z(), 0.3f);
  EXPECT_LT(box.max.z(), 10.0f);
  EXPECT_NE(cloud.vertices.front().r, cloud.vertices[cloud.size() / 2].r);
}

// ---------------------------------------------------------------- bad input

class BadPcd : public ::testing::Test {
 protected:
  ::testing::AssertionResult rejects(const std::string& bytes, std::vector<std::string> fragments) {
    write_bytes(dir_ / "bad.pcd", bytes);
    fragments.insert(fragments.begin(), "bad.pcd");
    return fails_with([&] { load_point_cloud(dir_ / "bad.pcd"); }, fragments);
  }
  static Header with(std::string Header::*member, std::string value) {
    Header h;
    h.*member = std::move(value);
    return h;
  }
  std::filesystem::path dir_ = handloco::test::output_dir();
};

TEST_F(BadPcd, InconsistentHeader) {
  Header organised;
  organised.width = "640";
  organised.height = "480";
  organised.points = "100";
  EXPECT_TRUE(rejects(pcd_header(organised), {"bad.pcd:11:", "WIDTH 640 x HEIGHT 480 = 307200 but POINTS 100"}));
  EXPECT_TRUE(rejects(pcd_header(with(&Header::sizes, "4 4 4")), {"bad.pcd:4:", "SIZE has 3 values for 4 FIELDS"}));
  EXPECT_TRUE(rejects(pcd_header(with(&Header::types, "F F F")), {"bad.pcd:5:", "TYPE has 3 values for 4 FIELDS"}));
  EXPECT_TRUE(rejects(pcd_header(with(&Header::counts, "1 1")), {"bad.pcd:6:", "COUNT has 2 values"}));
  EXPECT_TRUE(rejects(pcd_header(with(&Header::types, "F F X F")), {"bad.pcd:5:", "unknown TYPE 'X'", "field 'z'"}));
  EXPECT_TRUE(rejects(pcd_header(with(&Header::sizes, "4 4 2 4")), {"bad.pcd:5:", "floats are 4 or 8 bytes"}));
  EXPECT_TRUE(rejects(pcd_header(with(&Header::sizes, "4 4 4 3")), {"bad.pcd:5:", "SIZE 3"}));
  EXPECT_TRUE(rejects(pcd_header(with(&Header::counts, "1 1 1 0")), {"bad.pcd:6:", "COUNT '0'"}));
  EXPECT_TRUE(rejects(pcd_header(with(&Header::width, "-3")), {"bad.pcd:7:", "WIDTH '-3'"}));
  EXPECT_TRUE(rejects(pcd_header(with(&Header::data, "binary_lz4")), {"bad.pcd:11:", "unknown DATA encoding 'binary_lz4'"}));
  Header overflow;
  overflow.width = "9223372036854775808";
  overflow.height = "4";
  EXPECT_TRUE(rejects(pcd_header(overflow), {"bad.pcd:11:", "overflows"}));
  EXPECT_TRUE(rejects("# .PCD v0.7\nVERSION 0.7\nCOLOR red\n", {"bad.pcd:3:", "unknown PCD header keyword 'COLOR'"}));
  EXPECT_TRUE(rejects("# .PCD v0.7\nVERSION 0.7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\n", {"bad.pcd:", "file ends inside the header (no DATA line)"}));
  EXPECT_TRUE(rejects("# .PCD v0.7\nVERSION 0.7\nWIDTH 1\nPOINTS 1\nDATA ascii\n1 2 3\n", {"bad.pcd:5:", "no FIELDS"}));
}

TEST_F(BadPcd, MissingOrMistypedAttributes) {
  Header no_x = with(&Header::fields, "y z w rgb");
  EXPECT_TRUE(rejects(pcd_header(no_x), {"bad.pcd:11:", "no 'x' field"}));
  Header small_rgb = with(&Header::sizes, "4 4 4 1");
  small_rgb.types = "F F F U";
  EXPECT_TRUE(rejects(pcd_header(small_rgb), {"bad.pcd:3:", "packed colour 'rgb' has type uint8"}));
  EXPECT_TRUE(rejects(pcd_header(with(&Header::counts, "3 1 1 1")), {"bad.pcd:3:", "'x' has COUNT 3"}));
  Header both = with(&Header::fields, "x y z rgb");
  both.fields = "x y z rgb rgba";
  both.sizes = "4 4 4 4 4";
  both.types = "F F F F U";
  both.counts = "1 1 1 1 1";
  EXPECT_TRUE(rejects(pcd_header(both), {"bad.pcd:3:", "both 'rgb'"}));
}

TEST_F(BadPcd, CountsBeyondTheFile) {
  Bytes one_point;
  one_point.put(1.0f).put(2.0f).put(3.0f).put(0.0f);
  Header huge;
  huge.width = huge.points = "1099511627776";
  EXPECT_TRUE(rejects(pcd_header(huge) + one_point.str(), {"bad.pcd:11:", "POINTS 1099511627776 of 16 bytes but only 16 bytes"}));
  Header truncated;
  EXPECT_TRUE(rejects(pcd_header(truncated) + one_point.str(), {"bad.pcd:11:", "POINTS 3 of 16 bytes", "truncated"}));
  huge.data = "ascii";
  EXPECT_TRUE(rejects(pcd_header(huge) + "1 2 3 0\n", {"bad.pcd:13:", "file ends after 1 of the 1099511627776 points"}));
}

TEST_F(BadPcd, AsciiBodyErrors) {
  Header h = with(&Header::data, "ascii");
  EXPECT_TRUE(rejects(pcd_header(h) + "1 2 3 0\n1 2 3 0\n", {"bad.pcd:14:", "file ends after 2 of the 3 points"}));
  EXPECT_TRUE(rejects(pcd_header(h) + "1 2 3 0\n1 2 3\n1 2 3 0\n", {"bad.pcd:13:", "3 values, expected 4"}));
  EXPECT_TRUE(rejects(pcd_header(h) + "1 2 3 0\n1 2 3 0\n1 2 3 0\n1 2 3 0\n", {"bad.pcd:15:", "more points than POINTS 3"}));
  EXPECT_TRUE(rejects(pcd_header(h) + "1 2 3 0\n1 2 three 0\n1 2 3 0\n", {"bad.pcd:13:", "value 'three' for 'z'"}));
}

TEST_F(BadPcd, CompressedDataErrors) {
  Header h = with(&Header::data, "binary_compressed");
  Bytes blocks;
  for (int i = 0; i < 12; ++i) blocks.put(static_cast<float>(i));
  const std::string raw = blocks.str();  // 3 points x 16 bytes
  const std::string good = lzf_literals(raw);
  EXPECT_TRUE(rejects(pcd_header(h) + "abc", {"bad.pcd:11:", "lacks its 8-byte size prefix"}));
  Bytes beyond;
  beyond.put(std::uint32_t{100000}).put(std::uint32_t{48});
  EXPECT_TRUE(rejects(pcd_header(h) + beyond.str() + good, {"bad.pcd:11:", "compressed size 100000", "truncated"}));
  EXPECT_TRUE(rejects(pcd_header(h) + compressed_body(raw + "xxxx", good), {"bad.pcd:11:", "uncompressed size 52", "is 48"}));
  // A size prefix claiming more than LZF can expand to: refused before allocating.
  Header many = h;
  many.width = many.points = "1000";
  Bytes greedy;
  greedy.put(std::uint32_t{10}).put(std::uint32_t{16000}).text("0123456789");
  EXPECT_TRUE(rejects(pcd_header(many) + greedy.str(), {"bad.pcd:11:", "more than LZF can expand"}));
  // A back-reference before the start of the output.
  std::string corrupt = std::string("\x01", 1) + "ab" + std::string("\xe0\x10\x20", 3) + good;
  EXPECT_TRUE(rejects(pcd_header(h) + compressed_body(raw, corrupt), {"bad.pcd:11:", "corrupt binary_compressed data", "before the start"}));
  // A stream that stops short of the declared size.
  EXPECT_TRUE(rejects(pcd_header(h) + compressed_body(raw, lzf_literals(raw.substr(0, 40))), {"bad.pcd:11:", "expands to 40 bytes"}));
}

}  // namespace
}  // namespace handloco::render
