// The live map's renderer side (renderer.hpp: prepare_cloud, swap_cloud): a cloud
// prepared on another thread while frames are drawn, swapped in between two frames,
// is what the next frame shows (both raster paths, lavapipe, validation on: any
// validation message fails the test, vk_test_support.hpp), and the old one is gone.

#include <gtest/gtest.h>

#include <thread>

#include "handloco/vulkan/renderer.hpp"
#include "vk_test_support.hpp"

namespace handloco::vulkan::testing {
namespace {

class VkSwap : public VkTest {};

// A wall of points 2 m ahead of the default view, in one colour.
render::PointCloud wall(Rgb color) {
  render::PointCloud cloud;
  for (int i = -20; i <= 20; ++i) {
    for (int j = -20; j <= 20; ++j) {
      cloud.vertices.emplace_back(0.05f * static_cast<float>(i), 0.05f * static_cast<float>(j), -2.0f, color.r,
                                  color.g, color.b, 255);
    }
  }
  return cloud;
}

TEST_F(VkSwap, ACloudPreparedOnAnotherThreadIsShownFromTheNextFrame) {
  const Rgb old_color{200, 40, 40}, new_color{40, 200, 60};
  renderer->set_cloud(wall(old_color));
  FrameDesc desc;
  desc.width = 64;
  desc.height = 48;
  desc.point_radius_m = 0.03f;
  for (RasterPath path : {RasterPath::Compute, RasterPath::Points}) {
    desc.path = path;
    renderer->set_cloud(wall(old_color));
    PreparedCloud prepared;
    // Frames keep coming while the other thread prepares the new map.
    std::thread worker([&] { prepared = renderer->prepare_cloud(wall(new_color)); });
    int frames = 0;
    for (; frames < 3; ++frames) {
      renderer->draw(desc);
      EXPECT_GT(count_pixels(renderer->read_back().at(0), old_color), 100) << path_name(path);
    }
    worker.join();
    EXPECT_EQ(prepared.point_count(), 41u * 41u);
    renderer->swap_cloud(std::move(prepared));
    EXPECT_EQ(renderer->point_count(), 41u * 41u);
    renderer->draw(desc);
    const RgbImage after = renderer->read_back().at(0);
    EXPECT_GT(count_pixels(after, new_color), 100) << path_name(path);
    EXPECT_EQ(count_pixels(after, old_color), 0) << path_name(path);
  }
}

TEST_F(VkSwap, AMovedFromCloudIsRefused) {
  PreparedCloud empty;
  EXPECT_THROW(renderer->swap_cloud(std::move(empty)), std::invalid_argument);
}

}  // namespace
}  // namespace handloco::vulkan::testing
