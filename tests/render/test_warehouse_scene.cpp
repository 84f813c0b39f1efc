// The bundled warehouse scene: deterministic from its seed, laid out as
// docs/point-clouds.md says (floor, racks either side of a free aisle down -Z,
// a target box in a colour of its own), sampled like an RTAB-Map export, and
// the file in assets/ is what the documented command regenerates.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>
#include <unordered_map>

#include "cloud_test_support.hpp"
#include "handloco/render/cloud_loader.hpp"
#if HANDLOCO_HAS_PCL
#include "handloco/render/pcl_reference.hpp"
#endif
#include "handloco/render/warehouse_scene.hpp"

namespace handloco::render {
namespace {

const std::filesystem::path kBundled = std::filesystem::path(HANDLOCO_SOURCE_DIR) / "assets/scenes/warehouse.ply";

const WarehouseScene& default_scene() {
  static const WarehouseScene scene = generate_warehouse_scene();
  return scene;
}

bool magenta(const CloudVertex& v) { return v.r > 170 && v.b > 130 && v.g < 90; }

TEST(WarehouseScene, SameSeedSameCloudOtherSeedOtherCloud) {
  const WarehouseScene again = generate_warehouse_scene();
  EXPECT_TRUE(test::same_cloud(again.cloud, default_scene().cloud));
  WarehouseSceneParams other;
  other.seed = 2;
  const WarehouseScene different = generate_warehouse_scene(other);
  EXPECT_FALSE(test::same_cloud(different.cloud, default_scene().cloud));
  // The layout's fixed parts stay: the target is where the docs say, whatever the seed.
  EXPECT_EQ(different.target_box.min, default_scene().target_box.min);
}

TEST(WarehouseScene, FrameAndLayout) {
  const WarehouseScene& scene = default_scene();
  const PointCloud& cloud = scene.cloud;
  ASSERT_GT(cloud.size(), 100000u);
  const Aabb box = bounding_box(cloud);
  // +Y up from a floor at 0, the aisle down -Z from the origin, racks either side.
  EXPECT_NEAR(box.min.y(), -0.05f, 0.03f);
  EXPECT_GT(box.max.y(), 2.5f);
  EXPECT_LT(box.min.z(), -7.0f);
  EXPECT_LT(box.max.z(), 1.5f);
  EXPECT_LT(box.min.x(), -1.2f);
  EXPECT_GT(box.max.x(), 1.2f);
  EXPECT_TRUE(scene.aisle.contains(scene.start_position + Eigen::Vector3f(0, 0.5f, 0)));
  EXPECT_LT(scene.aisle.max.z() - scene.aisle.min.z(), 10.0f);
  EXPECT_GT(scene.aisle.max.z() - scene.aisle.min.z(), 6.0f);
  EXPECT_NEAR(scene.aisle.max.x() - scene.aisle.min.x(), 1.2f, 1e-5f);  // narrow

  std::size_t floor = 0, in_aisle = 0, right = 0, left = 0, target = 0, magenta_elsewhere = 0;
  Aabb target_with_noise = scene.target_box;
  target_with_noise.min -= Eigen::Vector3f::Constant(0.03f);
  target_with_noise.max += Eigen::Vector3f::Constant(0.03f);
  // The aisle's inside, kept clear of the racks' faces by more than the sensor noise.
  Aabb aisle_core = scene.aisle;
  aisle_core.min += Eigen::Vector3f(0.05f, 0.05f, 0.1f);
  aisle_core.max -= Eigen::Vector3f(0.05f, 0.05f, 0.1f);
  for (const CloudVertex& v : cloud.vertices) {
    const Eigen::Vector3f p = v.position();
    floor += std::abs(p.y()) < 0.02f ? 1 : 0;
    in_aisle += aisle_core.contains(p) ? 1 : 0;
    right += p.x() > 0.6f && p.y() > 0.2f ? 1 : 0;
    left += p.x() < -0.6f && p.y() > 0.2f ? 1 : 0;
    if (magenta(v)) (target_with_noise.contains(p) ? target : magenta_elsewhere) += 1;
  }
  EXPECT_GT(floor, cloud.size() / 20);
  EXPECT_EQ(in_aisle, 0u) << "the aisle must be free";
  EXPECT_GT(right, cloud.size() / 5);
  EXPECT_GT(left, cloud.size() / 5);
  EXPECT_GT(target, 500u) << "the target box must be seen";
  EXPECT_EQ(magenta_elsewhere, 0u) << "nothing else has the target's colour";
  // On the right rack, at reach height, facing the aisle.
  EXPECT_GT(scene.target_box.min.x(), 0.55f);
  EXPECT_GT(scene.target_box.min.y(), 0.5f);
  EXPECT_LT(scene.target_box.max.y(), 1.5f);
}

TEST(WarehouseScene, VariedBoxes) {
  const WarehouseScene& scene = default_scene();
  std::size_t boxes = 0;
  float smallest = 1e9f, largest = 0.0f;
  for (const SceneSolid& solid : scene.solids) {
    const Eigen::Vector3f size = solid.box.size();
    if (size.maxCoeff() > 1.0f) continue;  // structure: posts, beams, decks, walls, floor
    ++boxes;
    smallest = std::min(smallest, size.prod());
    largest = std::max(largest, size.prod());
  }
  EXPECT_GT(boxes, 100u);
  EXPECT_GT(largest / smallest, 8.0f);
}

// RTAB-Map-like sampling: nearest neighbours 1-2 cm apart on surfaces.
TEST(WarehouseScene, SampleSpacing) {
  const PointCloud& cloud = default_scene().cloud;
  const float cell = 0.05f;
  auto key = [cell](const Eigen::Vector3f& p) {
    const auto i = static_cast<std::int64_t>(std::floor(p.x() / cell)) + 1000;
    const auto j = static_cast<std::int64_t>(std::floor(p.y() / cell)) + 1000;
    const auto k = static_cast<std::int64_t>(std::floor(p.z() / cell)) + 1000;
    return (i << 42) | (j << 21) | k;
  };
  std::unordered_map<std::int64_t, std::vector<std::uint32_t>> grid;
  for (std::uint32_t i = 0; i < cloud.size(); ++i) grid[key(cloud.vertices[i].position())].push_back(i);
  std::vector<float> nearest;
  for (std::size_t i = 0; i < cloud.size(); i += 97) {
    const Eigen::Vector3f p = cloud.vertices[i].position();
    float best = cell;
    for (float dx = -1; dx <= 1; ++dx)
      for (float dy = -1; dy <= 1; ++dy)
        for (float dz = -1; dz <= 1; ++dz) {
          const auto it = grid.find(key(p + Eigen::Vector3f(dx, dy, dz) * cell));
          if (it == grid.end()) continue;
          for (std::uint32_t j : it->second) {
            if (j != i) best = std::min(best, (cloud.vertices[j].position() - p).norm());
          }
        }
    nearest.push_back(best);
  }
  std::nth_element(nearest.begin(), nearest.begin() + nearest.size() / 2, nearest.end());
  const float median = nearest[nearest.size() / 2];
  EXPECT_GT(median, 0.008f);
  EXPECT_LT(median, 0.02f);
}

TEST(WarehouseScene, BundledFileIsTheSeedOneSceneAndFitsTheBudget) {
  ASSERT_TRUE(std::filesystem::exists(kBundled)) << kBundled << ": regenerate with the command in docs/point-clouds.md";
  EXPECT_LE(std::filesystem::file_size(kBundled), 10'000'000u);
  CloudLoadReport report;
  const PointCloud bundled = load_point_cloud(kBundled, {}, &report);
  EXPECT_EQ(report.encoding, "binary_little_endian");
  EXPECT_TRUE(report.fast_path);
  EXPECT_EQ(std::filesystem::file_size(kBundled) - 31 * bundled.size() < 1000, true) << "RTAB-Map layout: 31 B/point";
  // Tolerances only against another platform's floating point; on this one it is exact.
  EXPECT_TRUE(test::same_cloud(bundled, default_scene().cloud, 1e-5f));
#if HANDLOCO_HAS_PCL  // PCL reads it as RTAB-Map's own exports (the Windows build has no PCL)
  EXPECT_TRUE(test::same_cloud(load_point_cloud_with_pcl(kBundled), bundled));
#endif

  std::ifstream in(std::filesystem::path(kBundled).replace_extension(".json"));
  ASSERT_TRUE(in) << "the scene's description is missing";
  const nlohmann::json description = nlohmann::json::parse(in);
  EXPECT_EQ(description.at("points").get<std::size_t>(), bundled.size());
  EXPECT_EQ(description.at("params").at("seed").get<int>(), 1);
  EXPECT_FLOAT_EQ(description.at("target_box").at("box").at("min")[0].get<float>(), default_scene().target_box.min.x());
}

}  // namespace
}  // namespace handloco::render
