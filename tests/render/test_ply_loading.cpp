// PLY loading from crafted files: every encoding, the RTAB-Map layout, other
// properties and elements, and headers that are corrupt, truncated or hostile.

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <limits>
#include <string>

#include "cloud_test_support.hpp"
#include "handloco/render/cloud_loader.hpp"

namespace handloco::render {
namespace {

using namespace test;  // cloud_test_support.hpp: crafted files, loading, failure checks

const char* kRtabmapProperties =
    "property float x\nproperty float y\nproperty float z\n"
    "property uchar red\nproperty uchar green\nproperty uchar blue\n"
    "property float normal_x\nproperty float normal_y\nproperty float normal_z\nproperty float curvature\n";

struct RtabPoint {
  float x, y, z;
  std::uint8_t r, g, b;
  float nx, ny, nz, curvature;
};
const RtabPoint kPoints[] = {
    {1.5f, -2.25f, 3.0f, 10, 20, 30, 0.0f, 1.0f, 0.0f, 0.01f},
    {kNaN, 0.0f, 0.0f, 1, 2, 3, 1.0f, 0.0f, 0.0f, 0.0f},  // dropped
    {-0.125f, 0.5f, 1e-3f, 255, 128, 0, 0.0f, 0.0f, -1.0f, 0.5f},
};

std::string rtabmap_binary(bool big_endian) {
  Bytes bytes(big_endian);
  bytes.text(std::string("ply\nformat ") + (big_endian ? "binary_big_endian" : "binary_little_endian") +
             " 1.0\ncomment RTAB-Map export\nelement vertex 3\n" + kRtabmapProperties + "end_header\n");
  for (const RtabPoint& p : kPoints) {
    bytes.put(p.x).put(p.y).put(p.z).put(p.r).put(p.g).put(p.b).put(p.nx).put(p.ny).put(p.nz).put(p.curvature);
  }
  return bytes.str();
}

void expect_rtab_points(const PointCloud& cloud) {
  ASSERT_EQ(cloud.size(), 2u);
  ASSERT_TRUE(cloud.has_normals());
  ASSERT_TRUE(cloud.has_curvature());
  EXPECT_EQ(cloud.vertices[0], CloudVertex(1.5f, -2.25f, 3.0f, 10, 20, 30, 255));
  EXPECT_EQ(cloud.vertices[1], CloudVertex(-0.125f, 0.5f, 1e-3f, 255, 128, 0, 255));
  EXPECT_EQ(cloud.normals[0], Eigen::Vector3f(0, 1, 0));
  EXPECT_EQ(cloud.normals[1], Eigen::Vector3f(0, 0, -1));
  EXPECT_EQ(cloud.curvature[0], 0.01f);
  EXPECT_EQ(cloud.curvature[1], 0.5f);
}

TEST(PlyLoading, RtabmapLayoutLittleEndianUsesTheFastPath) {
  CloudLoadReport report;
  const PointCloud cloud = load_written("map.ply", rtabmap_binary(false), &report);
  expect_rtab_points(cloud);
  EXPECT_EQ(report.format, "ply");
  EXPECT_EQ(report.encoding, "binary_little_endian");
  EXPECT_EQ(report.declared_points, 3u);
  EXPECT_EQ(report.non_finite_dropped, 1u);
  EXPECT_EQ(report.loaded_points, 2u);
  EXPECT_TRUE(report.fast_path);
  EXPECT_THAT(report.fields, ::testing::ElementsAre("x", "y", "z", "red", "green", "blue", "normal_x", "normal_y", "normal_z", "curvature"));
}

TEST(PlyLoading, BigEndianGivesTheSameCloud) {
  CloudLoadReport report;
  expect_rtab_points(load_written("map.ply", rtabmap_binary(true), &report));
  EXPECT_EQ(report.encoding, "binary_big_endian");
}

TEST(PlyLoading, AsciiGivesTheSameCloud) {
  CloudLoadReport report;
  expect_rtab_points(load_written("map.ply",
                                  std::string("ply\nformat ascii 1.0\nelement vertex 3\n") + kRtabmapProperties +
                                      "end_header\n"
                                      "1.5 -2.25 3 10 20 30 0 1 0 0.01\n"
                                      "nan 0 0 1 2 3 1 0 0 0\n"
                                      "-0.125 0.5 0.001 255 128 0 0 0 -1 0.5\n",
                                  &report));
  EXPECT_EQ(report.encoding, "ascii");
}

TEST(PlyLoading, OtherPropertiesAndElementsAreIgnored) {
  // PCL's writer adds a camera element; meshes have faces; scanners add per-vertex extras.
  Bytes bytes;
  bytes.text(
      "ply\nformat binary_little_endian 1.0\n"
      "element info 2\nproperty int id\nproperty double stamp\n"
      "element vertex 2\nproperty int flags\nproperty float x\nproperty double quality\nproperty float y\nproperty float z\n"
      "property uchar red\nproperty uchar green\nproperty uchar blue\nproperty uchar alpha\n"
      "element face 1\nproperty list uchar int vertex_indices\n"
      "element camera 1\nproperty float view_px\nend_header\n");
  bytes.put(std::int32_t{7}).put(1.0).put(std::int32_t{8}).put(2.0);
  bytes.put(std::int32_t{-1}).put(1.0f).put(0.25).put(2.0f).put(3.0f).put(std::uint8_t{9}).put(std::uint8_t{8}).put(std::uint8_t{7}).put(std::uint8_t{6});
  bytes.put(std::int32_t{-2}).put(4.0f).put(0.5).put(5.0f).put(6.0f).put(std::uint8_t{1}).put(std::uint8_t{2}).put(std::uint8_t{3}).put(std::uint8_t{4});
  bytes.put(std::uint8_t{3}).put(std::int32_t{0}).put(std::int32_t{1}).put(std::int32_t{0}).put(0.0f);
  const PointCloud cloud = load_written("extras.ply", bytes.str());
  ASSERT_EQ(cloud.size(), 2u);
  EXPECT_EQ(cloud.vertices[0], CloudVertex(1, 2, 3, 9, 8, 7, 6));
  EXPECT_EQ(cloud.vertices[1], CloudVertex(4, 5, 6, 1, 2, 3, 4));
  EXPECT_FALSE(cloud.has_normals());
  EXPECT_FALSE(cloud.has_curvature());
}

TEST(PlyLoading, AsciiSkipsElementsBeforeTheVertices) {
  const PointCloud cloud = load_written(
      "a.ply",
      "ply\r\nformat ascii 1.0\r\nelement face 2\r\nproperty list uchar int vertex_indices\r\n"
      "element vertex 1\r\nproperty float x\r\nproperty float y\r\nproperty float z\r\nend_header\r\n"
      "3 0 1 2\r\n4 0 1 2 3\r\n"
      "  7.5\t-1   2  \r\n");
  ASSERT_EQ(cloud.size(), 1u);
  EXPECT_EQ(cloud.vertices[0], CloudVertex(7.5f, -1, 2, 255, 255, 255, 255));  // no colour: white
}

TEST(PlyLoading, GeneralTypesAreConverted) {
  // Double coordinates, 16-bit and float colour channels, nx/ny/nz spellings: the general loop.
  Bytes bytes;
  bytes.text(
      "ply\nformat binary_little_endian 1.0\nelement vertex 2\n"
      "property double x\nproperty double y\nproperty double z\n"
      "property ushort red\nproperty float green\nproperty uchar blue\n"
      "property double nx\nproperty double ny\nproperty double nz\nend_header\n");
  bytes.put(0.1).put(1e300).put(0.3).put(std::uint16_t{65535}).put(0.5f).put(std::uint8_t{7}).put(0.0).put(0.0).put(1.0);  // y beyond float: dropped
  bytes.put(0.1).put(0.2).put(0.3).put(std::uint16_t{257}).put(2.0f).put(std::uint8_t{7}).put(0.0).put(1.0).put(0.0);
  CloudLoadReport report;
  const PointCloud cloud = load_written("general.ply", bytes.str(), &report);
  EXPECT_FALSE(report.fast_path);
  EXPECT_EQ(report.non_finite_dropped, 1u);
  ASSERT_EQ(cloud.size(), 1u);
  EXPECT_EQ(cloud.vertices[0], CloudVertex(0.1f, 0.2f, 0.3f, 1, 255, 7, 255));
  EXPECT_EQ(cloud.normals[0], Eigen::Vector3f(0, 1, 0));
}

TEST(PlyLoading, EmptyVertexElementGivesAnEmptyCloud) {
  EXPECT_TRUE(load_written("empty.ply", "ply\nformat binary_little_endian 1.0\nelement vertex 0\nproperty float x\nproperty float y\nproperty float z\nend_header\n").empty());
}

TEST(PlyLoading, AsciiNonFiniteSpellingsAreDropped) {
  const PointCloud cloud = load_written(
      "inf.ply",
      "ply\nformat ascii 1.0\nelement vertex 4\nproperty float x\nproperty float y\nproperty float z\nend_header\n"
      "inf 0 0\n0 -inf 0\n0 0 1e999\n1 +2 -3\n");
  ASSERT_EQ(cloud.size(), 1u);
  EXPECT_EQ(cloud.vertices[0].position(), Eigen::Vector3f(1, 2, -3));
}

// ---------------------------------------------------------------- bad input

class BadPly : public ::testing::Test {
 protected:
  // Writes `bytes` as bad.ply and expects InputError naming it with `fragments`.
  ::testing::AssertionResult rejects(const std::string& bytes, std::vector<std::string> fragments) {
    write_bytes(dir_ / "bad.ply", bytes);
    fragments.insert(fragments.begin(), "bad.ply");
    return fails_with([&] { load_point_cloud(dir_ / "bad.ply"); }, fragments);
  }
  std::filesystem::path dir_ = handloco::test::output_dir();
};

const std::string kXyz = "property float x\nproperty float y\nproperty float z\n";

TEST_F(BadPly, CountBeyondTheFileSize) {
  Bytes bytes;
  bytes.text("ply\nformat binary_little_endian 1.0\nelement vertex 1000\n" + kXyz + "end_header\n");
  bytes.put(1.0f).put(2.0f).put(3.0f);
  EXPECT_TRUE(rejects(bytes.str(), {"bad.ply:3:", "1000 vertices of 12 bytes", "only 12 bytes follow"}));
}

TEST_F(BadPly, AbsurdCountsFailBeforeAnyAllocation) {
  EXPECT_TRUE(rejects("ply\nformat binary_little_endian 1.0\nelement vertex 1099511627776\n" + kXyz + "end_header\n",
                      {"bad.ply:3:", "1099511627776 vertices"}));
  EXPECT_TRUE(rejects("ply\nformat binary_little_endian 1.0\nelement vertex 18446744073709551615\n" + kXyz + "end_header\n",
                      {"bad.ply:3:", "18446744073709551615 vertices"}));
  EXPECT_TRUE(rejects("ply\nformat ascii 1.0\nelement vertex 1099511627776\n" + kXyz + "end_header\n1 2 3\n",
                      {"bad.ply:9:", "file ends after 1 of the 1099511627776 vertices"}));
  // An element before the vertices with an absurd count must not wrap the offset around.
  EXPECT_TRUE(rejects("ply\nformat binary_little_endian 1.0\nelement junk 4611686018427387904\nproperty double a\nproperty double b\n"
                      "element vertex 1\n" + kXyz + "end_header\n",
                      {"bad.ply:3:", "junk", "more than the file holds"}));
}

TEST_F(BadPly, CountsThatAreNotNumbers) {
  EXPECT_TRUE(rejects("ply\nformat ascii 1.0\nelement vertex 18446744073709551616\n" + kXyz + "end_header\n", {"bad.ply:3:", "count"}));
  EXPECT_TRUE(rejects("ply\nformat ascii 1.0\nelement vertex -5\n" + kXyz + "end_header\n", {"bad.ply:3:", "'-5'"}));
  EXPECT_TRUE(rejects("ply\nformat ascii 1.0\nelement vertex 12abc\n" + kXyz + "end_header\n", {"bad.ply:3:", "'12abc'"}));
}

TEST_F(BadPly, UnknownTypesAndKeywords) {
  EXPECT_TRUE(rejects("ply\nformat binary_little_endian 1.0\nelement vertex 1\nproperty float x\nproperty float128 y\nproperty float z\nend_header\n",
                      {"bad.ply:5:", "unknown PLY type 'float128'"}));
  EXPECT_TRUE(rejects("ply\nformat binary_little_endian 1.0\nelement vertex 1\n" + kXyz + "property list float int idx\nend_header\n",
                      {"bad.ply:7:", "must be an integer type"}));
  EXPECT_TRUE(rejects("ply\nformat binary_little_endian 1.0\nvertices 1\n" + kXyz + "end_header\n", {"bad.ply:3:", "unknown PLY header keyword 'vertices'"}));
  EXPECT_TRUE(rejects("ply\nformat binary_middle_endian 1.0\nelement vertex 0\n" + kXyz + "end_header\n", {"bad.ply:2:", "binary_middle_endian"}));
  EXPECT_TRUE(rejects("ply\nformat ascii 2.0\nelement vertex 0\n" + kXyz + "end_header\n", {"bad.ply:2:", "version '2.0'"}));
}

TEST_F(BadPly, StructureErrors) {
  EXPECT_TRUE(rejects("ply\nproperty float x\nformat ascii 1.0\n", {"bad.ply:2:", "property before any element"}));
  EXPECT_TRUE(rejects("ply\nelement vertex 0\n" + kXyz + "end_header\n", {"bad.ply:6:", "before any format"}));
  EXPECT_TRUE(rejects("ply\nformat ascii 1.0\nformat ascii 1.0\n", {"bad.ply:3:", "second format"}));
  EXPECT_TRUE(rejects("ply\nformat ascii 1.0\nelement vertex 0\n" + kXyz + "element vertex 0\nend_header\n", {"bad.ply:7:", "declared twice"}));
  EXPECT_TRUE(rejects("ply\nformat ascii 1.0\nelement face 0\nproperty list uchar int vertex_indices\nend_header\n", {"bad.ply:5:", "no 'vertex' element"}));
  EXPECT_TRUE(rejects("ply\nformat binary_little_endian 1.0\nelement vertex 1\n" + kXyz + "property list uchar float extra\nend_header\n",
                      {"bad.ply:7:", "list property 'extra'"}));
  EXPECT_TRUE(rejects("ply\nformat binary_little_endian 1.0\nelement face 1\nproperty list uchar int vertex_indices\nelement vertex 0\n" + kXyz + "end_header\n",
                      {"bad.ply:3:", "list property and comes before 'vertex'"}));
}

TEST_F(BadPly, MissingOrMistypedAttributes) {
  EXPECT_TRUE(rejects("ply\nformat ascii 1.0\nelement vertex 0\nproperty float x\nproperty float z\nend_header\n", {"bad.ply:3:", "no 'y' field"}));
  EXPECT_TRUE(rejects("ply\nformat ascii 1.0\nelement vertex 0\nproperty int x\nproperty float y\nproperty float z\nend_header\n",
                      {"bad.ply:4:", "position field 'x' has type int32"}));
  EXPECT_TRUE(rejects("ply\nformat ascii 1.0\nelement vertex 0\n" + kXyz + "property float x\nend_header\n", {"bad.ply:7:", "'x' duplicates 'x' (line 4)"}));
  EXPECT_TRUE(rejects("ply\nformat ascii 1.0\nelement vertex 0\n" + kXyz + "property uchar red\nproperty uchar blue\nend_header\n",
                      {"bad.ply:", "without all of red, green and blue"}));
  EXPECT_TRUE(rejects("ply\nformat ascii 1.0\nelement vertex 0\n" + kXyz + "property int red\nproperty int green\nproperty int blue\nend_header\n",
                      {"bad.ply:7:", "colour field 'red' has type int32"}));
  EXPECT_TRUE(rejects("ply\nformat ascii 1.0\nelement vertex 0\n" + kXyz + "property float nx\nproperty float ny\nend_header\n",
                      {"bad.ply:7:", "without all three normal components"}));
}

TEST_F(BadPly, HeadersThatDoNotEnd) {
  EXPECT_TRUE(rejects("ply\nformat ascii 1.0\nelement vertex 1\n" + kXyz, {"bad.ply:", "file ends inside the header"}));
  EXPECT_TRUE(rejects("ply\nformat ascii 1.0\nelement vertex 1\n" + kXyz + "end_hea", {"file ends inside the header"}));
  // Binary junk where header lines should be.
  const char junk[] = "\x01\x02\x00\x7f garbage\n";
  EXPECT_TRUE(rejects("ply\nformat binary_little_endian 1.0\n" + std::string(junk, sizeof junk - 1), {"bad.ply:3:", "not text"}));
  // A header that never ends within the first MiB (no newline at all).
  EXPECT_TRUE(rejects("ply\ncomment " + std::string(std::size_t{3} << 20, 'a'), {"bad.ply:", "first 1048576 bytes"}));
}

TEST_F(BadPly, TruncatedAndMalformedData) {
  Bytes binary;
  binary.text("ply\nformat binary_big_endian 1.0\nelement vertex 3\n" + kXyz + "end_header\n");
  binary.put(1.0f).put(2.0f).put(3.0f).put(4.0f).put(5.0f).put(6.0f).put(7.0f);
  EXPECT_TRUE(rejects(binary.str(), {"bad.ply:3:", "3 vertices of 12 bytes", "only 28 bytes"}));

  const std::string ascii = "ply\nformat ascii 1.0\nelement vertex 3\n" + kXyz + "property uchar red\nproperty uchar green\nproperty uchar blue\nend_header\n";
  EXPECT_TRUE(rejects(ascii + "1 2 3 4 5 6\n1 2 3 4 5 6\n", {"bad.ply:13:", "file ends after 2 of the 3 vertices"}));
  EXPECT_TRUE(rejects(ascii + "1 2 3 4 5 6\n1 2 3 4 5\n1 2 3 4 5 6\n", {"bad.ply:12:", "5 values, expected 6"}));
  EXPECT_TRUE(rejects(ascii + "1 2 3 4 5 6 7\n", {"bad.ply:11:", "more than the 6 values"}));
  EXPECT_TRUE(rejects(ascii + "1 2 abc 4 5 6\n", {"bad.ply:11:", "value 'abc' for 'z' is not a float32"}));
  EXPECT_TRUE(rejects(ascii + "1 2 3 4 300 6\n", {"bad.ply:11:", "value '300' for 'green' is not a uint8"}));
  EXPECT_TRUE(rejects(ascii + "1 2 3 4 -1 6\n", {"bad.ply:11:", "'-1' for 'green'"}));
}

TEST_F(BadPly, NotAPointCloudFileAtAll) {
  EXPECT_TRUE(rejects("", {"neither PLY", "nor PCD"}));
  EXPECT_TRUE(rejects("\x89PNG\r\n\x1a\n", {"neither PLY", "'\\x89PNG"}));
  write_bytes(dir_ / "empty.ply", "");
  EXPECT_TRUE(fails_with([&] { load_ply(dir_ / "empty.ply"); }, {"empty.ply:1:", "not a PLY file"}));
  EXPECT_TRUE(fails_with([&] { load_point_cloud(dir_ / "missing.ply"); }, {"missing.ply", "does not exist"}));
  EXPECT_TRUE(fails_with([&] { load_point_cloud(dir_ / "."); }, {"is a directory"}));
}

}  // namespace
}  // namespace handloco::render
