// The Vulkan renderer's images: against an independent CPU reference rasterizer (written
// here from camera.hpp's math alone), between the two raster paths, and against golden
// PNGs under tests/render/golden/ (regenerate: HANDLOCO_UPDATE_GOLDEN=1, docs/rendering.md).

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>

#include "handloco/render/cloud_loader.hpp"
#include "handloco/vulkan/renderer.hpp"
#include "vk_scenes.hpp"
#include "vk_test_support.hpp"

namespace handloco::vulkan::testing {
namespace {

FrameDesc scene_view() {
  FrameDesc desc;
  desc.width = 160;
  desc.height = 120;
  desc.view.position = Eigen::Vector3f(0.0f, 1.3f, 2.0f);
  desc.view.orientation = Eigen::Quaternionf(Eigen::AngleAxisf(-0.45f, Eigen::Vector3f::UnitX()));  // looking down a bit
  desc.point_radius_m = 0.03f;
  desc.background = Rgb{20, 24, 32};
  return desc;
}

// The reference: each point's pixel square (diameter 2 r f / depth, clamped), nearest
// eye depth wins, ties to the smaller RGBA word; mono, no EDL, no vignette.
RgbImage cpu_reference(const render::PointCloud& cloud, const FrameDesc& d) {
  const float f = focal_length_px(d.lens, d.height);
  const Eigen::Matrix4f eye_from = eye_from_world(d.view);
  std::vector<std::uint64_t> words(static_cast<std::size_t>(d.width) * d.height, std::numeric_limits<std::uint64_t>::max());
  for (const render::CloudVertex& v : cloud.vertices) {
    const auto pixel = project_to_pixel(v.position(), d.view, d.lens, d.width, d.height);
    if (!pixel) continue;
    const float depth = -(eye_from * v.position().homogeneous()).z();
    const float half = 0.5f * std::clamp(2.0f * d.point_radius_m * f / depth, d.min_point_px, d.max_point_px);
    std::uint32_t depth_bits = 0, rgba = 0;
    std::memcpy(&depth_bits, &depth, 4);
    std::memcpy(&rgba, &v.r, 4);
    const std::uint64_t word = std::uint64_t{depth_bits} << 32 | rgba;
    const int x0 = std::max(0, static_cast<int>(std::ceil(pixel->x() - half - 0.5f)));
    const int x1 = std::min(d.width, static_cast<int>(std::ceil(pixel->x() + half - 0.5f)));
    const int y0 = std::max(0, static_cast<int>(std::ceil(pixel->y() - half - 0.5f)));
    const int y1 = std::min(d.height, static_cast<int>(std::ceil(pixel->y() + half - 0.5f)));
    for (int y = y0; y < y1; ++y) {
      for (int x = x0; x < x1; ++x) {
        std::uint64_t& w = words[static_cast<std::size_t>(y) * d.width + x];
        w = std::min(w, word);
      }
    }
  }
  RgbImage image(d.width, d.height, d.background);
  for (int y = 0; y < d.height; ++y) {
    for (int x = 0; x < d.width; ++x) {
      const std::uint64_t w = words[static_cast<std::size_t>(y) * d.width + x];
      if (w != std::numeric_limits<std::uint64_t>::max()) {
        image.set(x, y, Rgb{static_cast<std::uint8_t>(w), static_cast<std::uint8_t>(w >> 8), static_cast<std::uint8_t>(w >> 16)});
      }
    }
  }
  return image;
}

class VkGolden : public VkTest {};

TEST_F(VkGolden, ComputePathMatchesTheCpuReference) {
  const render::PointCloud cloud = cube_scene();
  renderer->set_cloud(cloud);
  const FrameDesc desc = scene_view();
  renderer->draw(desc);
  const RgbImage gpu = renderer->read_back().at(0);
  const RgbImage cpu = cpu_reference(cloud, desc);
  const ImageDiff d = compare(gpu, cpu);
  // Only float rounding at square edges may differ.
  if (d.differing_pixels > desc.width * desc.height / 100 || d.mean > 1.0) save_failure("cpu_reference", gpu, cpu);
  EXPECT_LE(d.differing_pixels, desc.width * desc.height / 100);
  EXPECT_LE(d.mean, 1.0);
  EXPECT_GT(count_pixels(gpu, desc.background), 100);                       // sky above the floor
  EXPECT_LT(count_pixels(gpu, desc.background), desc.width * desc.height / 2);  // the scene fills the rest
}

TEST_F(VkGolden, ComputeAndPointListPathsAgree) {
  renderer->set_cloud(cube_scene());
  FrameDesc desc = scene_view();
  for (bool stereo : {false, true}) {
    desc.stereo = stereo;
    desc.path = RasterPath::Compute;
    renderer->draw(desc);
    const std::vector<RgbImage> compute = renderer->read_back();
    desc.path = RasterPath::Points;
    renderer->draw(desc);
    const std::vector<RgbImage> points = renderer->read_back();
    ASSERT_EQ(compute.size(), points.size());
    for (std::size_t eye = 0; eye < compute.size(); ++eye) {
      const ImageDiff d = compare(compute[eye], points[eye]);
      if (d.differing_pixels > desc.width * desc.height / 50) save_failure("paths_" + std::to_string(eye), compute[eye], points[eye]);
      EXPECT_LE(d.differing_pixels, desc.width * desc.height / 50) << "stereo " << stereo << " eye " << eye;
      EXPECT_LE(d.mean, 2.0) << "stereo " << stereo << " eye " << eye;
    }
  }
}

TEST_F(VkGolden, CubeSceneGolden) {
  renderer->set_cloud(cube_scene());
  FrameDesc desc = scene_view();
  renderer->draw(desc);
  expect_matches_golden("vk_cubes", renderer->read_back().at(0), 8, 0.5);
}

TEST_F(VkGolden, EyeDomeLightingDarkensEdgesOnly) {
  renderer->set_cloud(cube_scene());
  FrameDesc desc = scene_view();
  renderer->draw(desc);
  const RgbImage plain = renderer->read_back().at(0);
  desc.edl = true;
  renderer->draw(desc);
  const RgbImage lit = renderer->read_back().at(0);
  // EDL only ever darkens, leaves the background alone, and changes a part of the image
  // (depth edges), not all of it.
  int darker = 0;
  for (int y = 0; y < plain.height(); ++y) {
    for (int x = 0; x < plain.width(); ++x) {
      const Rgb p = plain.at(x, y), q = lit.at(x, y);
      EXPECT_LE(q.r, p.r + 1);
      EXPECT_LE(q.g, p.g + 1);
      if (p == desc.background) {
        EXPECT_EQ(q, p);
      }
      if (q.r + q.g + q.b + 6 < p.r + p.g + p.b) ++darker;
    }
  }
  EXPECT_GT(darker, 200);
  EXPECT_LT(darker, plain.width() * plain.height() / 2);
  expect_matches_golden("vk_cubes_edl", lit, 8, 0.5);
}

TEST_F(VkGolden, WarehouseCropGolden) {
  // The bundled scene, downsampled to <= 100 k points, from the aisle's entrance, with EDL,
  // the vignette and a hand, in stereo.
  const render::PointCloud cloud =
      render::load_point_cloud(std::filesystem::path(HANDLOCO_SOURCE_DIR) / "assets/scenes/warehouse.ply", {.voxel_size = 0.06f});
  ASSERT_LE(cloud.size(), 100000u);
  ASSERT_GT(cloud.size(), 20000u);
  renderer->set_cloud(cloud);
  FrameDesc desc;
  desc.width = 128;
  desc.height = 128;
  desc.stereo = true;
  desc.view.position = Eigen::Vector3f(0.0f, 1.6f, -3.5f);  // mid-aisle: the racks behind are culled
  desc.point_radius_m = 0.03f;
  desc.edl = true;
  desc.vignette = 0.5f;
  HandFrame hand;
  hand.active = true;
  for (std::size_t i = 0; i < kJointCount; ++i) {
    hand.joints[i].position = Eigen::Vector3f(0.1f + 0.004f * static_cast<float>(i), 1.35f, -3.8f - 0.003f * static_cast<float>(i));
    hand.joints[i].flags = location_flags::kPositionValid;
  }
  desc.hand = make_hand_overlay(hand, Mode::Translation);
  const FrameStats stats = renderer->draw(desc);
  EXPECT_LT(stats.batches_drawn, stats.batches_total);  // the racks behind the viewer are culled
  const std::vector<RgbImage> eyes = renderer->read_back();
  ASSERT_EQ(eyes.size(), 2u);
  RgbImage both(256, 128);
  for (int eye = 0; eye < 2; ++eye) {
    for (int y = 0; y < 128; ++y) {
      for (int x = 0; x < 128; ++x) both.set(eye * 128 + x, y, eyes[eye].at(x, y));
    }
  }
  expect_matches_golden("vk_warehouse_stereo", both, 10, 0.8);
}

}  // namespace
}  // namespace handloco::vulkan::testing
