// The project's loaders against PCL 1.13, point for point: files PCL wrote in
// every format it writes, and files the project's PLY writer wrote, read by
// both. A disagreement in byte order, field offsets, padding, the rgb word or
// NaN handling shows up here.

#include <gtest/gtest.h>

#include <ostream>
#include <string>
#include <tuple>

#include "cloud_test_support.hpp"
#include "handloco/render/cloud_loader.hpp"
#include "handloco/render/pcl_reference.hpp"
#include "handloco/render/ply_writer.hpp"

namespace handloco::render {
namespace {

using test::finite_only;
using test::same_cloud;

struct PclCase {
  const char* name;
  PclFileFormat format;
  const char* extension;
  bool normals;
  bool alpha;
  bool ascii;  // text: values go through decimal, compare with a tolerance
};

const PclCase kCases[] = {
    {"pcd_binary_normals", PclFileFormat::PcdBinary, ".pcd", true, false, false},
    {"pcd_compressed_normals", PclFileFormat::PcdBinaryCompressed, ".pcd", true, false, false},
    {"pcd_ascii_normals", PclFileFormat::PcdAscii, ".pcd", true, false, true},
    {"pcd_binary_rgb", PclFileFormat::PcdBinary, ".pcd", false, false, false},
    {"pcd_compressed_rgba", PclFileFormat::PcdBinaryCompressed, ".pcd", false, true, false},
    {"pcd_ascii_rgba", PclFileFormat::PcdAscii, ".pcd", false, true, true},
    {"ply_binary_normals", PclFileFormat::PlyBinary, ".ply", true, false, false},
    {"ply_ascii_normals", PclFileFormat::PlyAscii, ".ply", true, false, true},
    {"ply_binary_rgba", PclFileFormat::PlyBinary, ".ply", false, true, false},
};

// gtest prints a failing parameter with this instead of its bytes.
void PrintTo(const PclCase& c, std::ostream* os) { *os << c.name; }

class PclWritten : public ::testing::TestWithParam<PclCase> {};

TEST_P(PclWritten, FastLoaderAgreesWithPcl) {
  const PclCase& c = GetParam();
  const std::filesystem::path dir = handloco::test::output_dir();
  PointCloud source = test::random_cloud(2000, 7);
  if (!c.normals) {
    source.normals.clear();
    source.curvature.clear();
  }
  if (!c.alpha) source = test::with_alpha(source, 255);
  const auto path = dir / (std::string(c.name) + c.extension);
  save_point_cloud_with_pcl(source, path, c.format, c.alpha);

  CloudLoadReport report;
  const PointCloud ours = load_point_cloud(path, {}, &report);
  const PointCloud pcl = load_point_cloud_with_pcl(path);
  const float tolerance = c.ascii ? 1e-5f : 0.0f;
  EXPECT_TRUE(same_cloud(ours, pcl, tolerance)) << c.name;
  // And both are the source without its non-finite points (PCL keeps alpha only for rgba).
  PointCloud expected = finite_only(source);
  if (c.normals && !c.alpha) expected = test::with_alpha(expected, 255);
  EXPECT_TRUE(same_cloud(ours, expected, tolerance)) << c.name;
  EXPECT_EQ(report.loaded_points, expected.size());
  if (!c.ascii) {
    EXPECT_TRUE(report.fast_path) << c.name;
  }
}

INSTANTIATE_TEST_SUITE_P(AllFormats, PclWritten, ::testing::ValuesIn(kCases),
                         [](const ::testing::TestParamInfo<PclCase>& param) { return std::string(param.param.name); });

class OurPly : public ::testing::TestWithParam<std::tuple<PlyEncoding, bool>> {};

TEST_P(OurPly, PclReadsWhatTheWriterWrites) {
  const auto [encoding, alpha] = GetParam();
  const std::filesystem::path dir = handloco::test::output_dir();
  const PointCloud source = finite_only(test::random_cloud(1500, 11));
  const auto path = dir / "ours.ply";
  write_ply(source, path, {encoding, alpha, "test"});
  const PointCloud ours = load_point_cloud(path);
  const PointCloud pcl = load_point_cloud_with_pcl(path);
  const PointCloud expected = alpha ? source : test::with_alpha(source, 255);
  // The writer's ASCII is shortest round-trip text: exact here too.
  EXPECT_TRUE(same_cloud(ours, expected));
  EXPECT_TRUE(same_cloud(pcl, expected));
}

INSTANTIATE_TEST_SUITE_P(Encodings, OurPly,
                         ::testing::Combine(::testing::Values(PlyEncoding::BinaryLittleEndian, PlyEncoding::BinaryBigEndian,
                                                              PlyEncoding::Ascii),
                                            ::testing::Bool()));

TEST(PlyWriter, RtabmapLayoutIs31BytesAPoint) {
  const std::filesystem::path dir = handloco::test::output_dir();
  const PointCloud source = finite_only(test::random_cloud(100, 3));
  write_ply(source, dir / "rtab.ply", {PlyEncoding::BinaryLittleEndian, false, ""});
  const std::string header =
      "ply\nformat binary_little_endian 1.0\nelement vertex " + std::to_string(source.size()) +
      "\nproperty float x\nproperty float y\nproperty float z\nproperty uchar red\nproperty uchar green\nproperty uchar blue\n"
      "property float normal_x\nproperty float normal_y\nproperty float normal_z\nproperty float curvature\nend_header\n";
  EXPECT_EQ(std::filesystem::file_size(dir / "rtab.ply"), header.size() + 31 * source.size());
  EXPECT_FALSE(std::filesystem::exists(dir / "rtab.ply.tmp"));
}

}  // namespace
}  // namespace handloco::render
