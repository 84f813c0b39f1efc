// Voxel downsampling: centroids, averaged attributes, the origin-anchored grid, determinism.

#include <gtest/gtest.h>

#include <memory>
#include <stdexcept>

#include "cloud_test_support.hpp"
#include "handloco/render/cloud_loader.hpp"
#include "handloco/render/ply_writer.hpp"
#include "handloco/render/voxel_downsample.hpp"

namespace handloco::render {
namespace {

TEST(VoxelDownsample, AveragesEachVoxel) {
  PointCloud cloud;
  cloud.vertices = {CloudVertex(0.01f, 0.01f, 0.01f, 10, 20, 30, 255), CloudVertex(0.03f, 0.05f, 0.07f, 11, 21, 31, 0),
                    CloudVertex(0.25f, 0.0f, 0.0f, 200, 0, 0, 255)};
  cloud.normals = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  cloud.curvature = {0.1f, 0.3f, 0.5f};
  const PointCloud out = voxel_downsample(cloud, 0.1f);
  ASSERT_EQ(out.size(), 2u);
  EXPECT_NEAR(out.vertices[0].x, 0.02f, 1e-7f);
  EXPECT_NEAR(out.vertices[0].y, 0.03f, 1e-7f);
  EXPECT_NEAR(out.vertices[0].z, 0.04f, 1e-7f);
  // Means rounded half up: (10 + 11) / 2 = 10.5 -> 11; alpha (255 + 0) / 2 -> 128.
  EXPECT_EQ(out.vertices[0].r, 11);
  EXPECT_EQ(out.vertices[0].g, 21);
  EXPECT_EQ(out.vertices[0].b, 31);
  EXPECT_EQ(out.vertices[0].a, 128);
  EXPECT_NEAR(out.normals[0].norm(), 1.0f, 1e-6f);
  EXPECT_NEAR(out.normals[0].x(), out.normals[0].y(), 1e-6f);
  EXPECT_NEAR(out.curvature[0], 0.2f, 1e-7f);
  EXPECT_EQ(out.vertices[1], cloud.vertices[2]);
}

TEST(VoxelDownsample, GridIsAnchoredAtTheOrigin) {
  PointCloud cloud;
  // Either side of 0 and of 0.1: three voxels, whatever the cloud's extent.
  cloud.vertices = {CloudVertex(-0.01f, 0, 0, 0, 0, 0), CloudVertex(0.01f, 0, 0, 0, 0, 0), CloudVertex(0.09f, 0, 0, 0, 0, 0),
                    CloudVertex(0.11f, 0, 0, 0, 0, 0)};
  const PointCloud out = voxel_downsample(cloud, 0.1f);
  ASSERT_EQ(out.size(), 3u);
  EXPECT_FLOAT_EQ(out.vertices[0].x, -0.01f);
  EXPECT_FLOAT_EQ(out.vertices[1].x, 0.05f);
  EXPECT_FLOAT_EQ(out.vertices[2].x, 0.11f);
  EXPECT_FALSE(out.has_normals());
}

TEST(VoxelDownsample, DeterministicAndOrderedByVoxel) {
  const PointCloud cloud = test::finite_only(test::random_cloud(20000, 5));
  const PointCloud a = voxel_downsample(cloud, 0.5f);
  const PointCloud b = voxel_downsample(cloud, 0.5f);
  EXPECT_TRUE(test::same_cloud(a, b));
  EXPECT_LT(a.size(), cloud.size());
  EXPECT_GT(a.size(), 1000u);  // 20 x 20 x 20 voxels over the 10 m cube, most occupied
  // z index, then y, then x: z never decreases by a whole voxel between neighbours.
  for (std::size_t i = 1; i < a.size(); ++i) ASSERT_GE(std::floor(a.vertices[i].z / 0.5f), std::floor(a.vertices[i - 1].z / 0.5f));
}

TEST(VoxelDownsample, RejectsBadSizes) {
  PointCloud cloud;
  cloud.vertices = {CloudVertex(0, 0, 0, 0, 0, 0), CloudVertex(1000, 0, 0, 0, 0, 0)};
  EXPECT_THROW(voxel_downsample(cloud, 0.0f), std::invalid_argument);
  EXPECT_THROW(voxel_downsample(cloud, -1.0f), std::invalid_argument);
  EXPECT_THROW(voxel_downsample(cloud, 1e-5f), std::invalid_argument);  // 10^8 voxels along x
  EXPECT_TRUE(voxel_downsample(PointCloud{}, 0.1f).empty());
}

TEST(VoxelDownsample, AsALoadOption) {
  const std::filesystem::path dir = handloco::test::output_dir();
  // Written without alpha: the loaded points are opaque.
  const PointCloud cloud = test::with_alpha(test::finite_only(test::random_cloud(5000, 9)), 255);
  write_ply(cloud, dir / "c.ply");
  const PointCloud loaded = load_point_cloud(dir / "c.ply", {1.0f});
  EXPECT_TRUE(test::same_cloud(loaded, voxel_downsample(cloud, 1.0f)));
  // A cloud read whole, thinned the same way afterwards; without a voxel size, the same cloud.
  const auto whole = std::make_shared<const PointCloud>(load_point_cloud(dir / "c.ply"));
  EXPECT_TRUE(test::same_cloud(*voxel_downsampled(whole, 1.0f), loaded));
  EXPECT_EQ(voxel_downsampled(whole, 0.0f), whole);
}

}  // namespace
}  // namespace handloco::render
