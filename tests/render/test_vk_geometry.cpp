// The Vulkan renderer against facts computed by hand, independent of any golden image:
// where a point lands, which of two points wins, that culled batches are not drawn, the
// vignette, the hand's colours and the stereo parallax. Both raster paths, on lavapipe
// with validation (any validation message fails: vk_test_support.hpp).

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "handloco/vulkan/batches.hpp"
#include "handloco/vulkan/renderer.hpp"
#include "vk_scenes.hpp"
#include "vk_test_support.hpp"

namespace handloco::vulkan::testing {
namespace {

const RasterPath kPaths[] = {RasterPath::Compute, RasterPath::Points};

Eigen::Quaternionf yaw(float degrees) {
  return Eigen::Quaternionf(Eigen::AngleAxisf(degrees * std::numbers::pi_v<float> / 180.0f, Eigen::Vector3f::UnitY()));
}

// The centroid of the pixels of one colour (NaN if none).
Eigen::Vector2f centroid(const RgbImage& image, Rgb color) {
  Eigen::Vector2f sum = Eigen::Vector2f::Zero();
  int n = 0;
  for (int y = 0; y < image.height(); ++y) {
    for (int x = 0; x < image.width(); ++x) {
      if (image.at(x, y) == color) {
        sum += Eigen::Vector2f(static_cast<float>(x) + 0.5f, static_cast<float>(y) + 0.5f);
        ++n;
      }
    }
  }
  return n == 0 ? Eigen::Vector2f::Constant(std::nanf("")) : Eigen::Vector2f(sum / static_cast<float>(n));
}

class VkGeometry : public VkTest {};

TEST_F(VkGeometry, APointLandsAtItsAnalyticallyProjectedPixel) {
  ASSERT_TRUE(renderer->compute_path_supported()) << renderer->device_name();
  FrameDesc desc;
  desc.width = 101;
  desc.height = 81;
  desc.lens.vertical_fov_rad = std::numbers::pi_v<float> / 3.0f;  // 60 degrees
  desc.view.position = Eigen::Vector3f(1.0f, 2.0f, 3.0f);
  desc.view.orientation = yaw(30.0f);
  desc.point_radius_m = 0.0f;  // one pixel
  // In the eye's frame: 0.35 m right, 0.2 m down, 2 m ahead (-Z).
  const Eigen::Vector3f eye_point(0.35f, -0.2f, -2.0f);
  const Eigen::Vector3f world = desc.view.position + desc.view.orientation * eye_point;
  const Rgb color{250, 30, 120};
  render::PointCloud cloud;
  add_point(cloud, world.x(), world.y(), world.z(), color.r, color.g, color.b);
  renderer->set_cloud(cloud);

  // By hand: f = h / (2 tan 30 deg); x right of the centre, y below it (image y is down).
  const float f = 81.0f / (2.0f * std::tan(std::numbers::pi_v<float> / 6.0f));
  const int px = static_cast<int>(std::floor(101.0f / 2.0f + f * 0.35f / 2.0f));
  const int py = static_cast<int>(std::floor(81.0f / 2.0f + f * 0.2f / 2.0f));
  const auto projected = project_to_pixel(world, desc.view, desc.lens, desc.width, desc.height);
  ASSERT_TRUE(projected);
  EXPECT_EQ(static_cast<int>(std::floor(projected->x())), px);
  EXPECT_EQ(static_cast<int>(std::floor(projected->y())), py);

  for (RasterPath path : kPaths) {
    desc.path = path;
    const FrameStats stats = renderer->draw(desc);
    EXPECT_EQ(stats.path, path);
    const RgbImage image = renderer->read_back().at(0);
    EXPECT_EQ(image.at(px, py), color) << path_name(path);
    EXPECT_EQ(count_pixels(image, color), 1) << path_name(path);
  }
}

TEST_F(VkGeometry, TheNearerPointWinsWhicheverComesFirst) {
  FrameDesc desc;
  desc.width = 64;
  desc.height = 64;
  desc.point_radius_m = 0.1f;  // 3.2 px at 2 m, 1.6 px at 4 m: the near square covers the far one
  const Rgb near_color{255, 0, 0}, far_color{0, 255, 0};
  for (bool near_first : {true, false}) {
    render::PointCloud cloud;
    if (near_first) add_point(cloud, 0.0f, 0.0f, -2.0f, 255, 0, 0);
    add_point(cloud, 0.0f, 0.0f, -4.0f, 0, 255, 0);
    if (!near_first) add_point(cloud, 0.0f, 0.0f, -2.0f, 255, 0, 0);
    renderer->set_cloud(cloud);
    for (RasterPath path : kPaths) {
      desc.path = path;
      renderer->draw(desc);
      const RgbImage image = renderer->read_back().at(0);
      EXPECT_EQ(image.at(32, 32), near_color) << path_name(path) << " near_first " << near_first;
      EXPECT_EQ(count_pixels(image, far_color), 0) << path_name(path);  // the far square is smaller, hidden
      EXPECT_GT(count_pixels(image, near_color), 4) << path_name(path);
    }
  }
}

TEST_F(VkGeometry, PointSizeFollowsPerspective) {
  // Diameter = 2 r f / depth pixels: r = 0.05 m at 2 m with f = 32 px gives 1.6 -> at 0.5 m 6.4.
  FrameDesc desc;
  desc.width = 64;
  desc.height = 64;
  desc.point_radius_m = 0.05f;
  render::PointCloud cloud;
  add_point(cloud, 0.0f, 0.0f, -0.5f, 255, 255, 255);
  renderer->set_cloud(cloud);
  for (RasterPath path : kPaths) {
    desc.path = path;
    renderer->draw(desc);
    const int covered = count_pixels(renderer->read_back().at(0), colors::kWhite);
    EXPECT_GE(covered, 5 * 5) << path_name(path);
    EXPECT_LE(covered, 7 * 7) << path_name(path);
  }
}

TEST_F(VkGeometry, ACulledBatchIsNotDrawn) {
  // Two clusters of exactly one batch each: red left of the view axis, green right of it.
  render::PointCloud cloud;
  for (std::uint32_t i = 0; i < kBatchSize; ++i) {
    const float u = static_cast<float>(i % 64) / 64.0f, v = static_cast<float>(i / 64) / 64.0f;
    add_point(cloud, -1.5f + u, -0.5f + v, -3.0f, 255, 0, 0);
    add_point(cloud, 0.5f + u, -0.5f + v, -3.0f, 0, 255, 0);
  }
  renderer->set_cloud(cloud);
  FrameDesc desc;
  desc.width = 96;
  desc.height = 96;
  for (RasterPath path : kPaths) {
    desc.path = path;
    desc.cull_view.reset();
    FrameStats stats = renderer->draw(desc);
    EXPECT_EQ(stats.batches_total, 2u);
    EXPECT_EQ(stats.batches_drawn, 2u);
    RgbImage image = renderer->read_back().at(0);
    EXPECT_GT(count_pixels(image, Rgb{255, 0, 0}), 100);
    EXPECT_GT(count_pixels(image, Rgb{0, 255, 0}), 100);

    // Cull with a view turned 45 degrees left: its frustum ends at the -Z axis, so the green
    // batch (x >= 0.5) is outside it, though it is inside the rendered view.
    desc.cull_view = ViewPose{Eigen::Vector3f::Zero(), yaw(45.0f)};
    stats = renderer->draw(desc);
    EXPECT_EQ(stats.batches_drawn, 1u) << path_name(path);
    EXPECT_EQ(stats.points_submitted, kBatchSize);
    image = renderer->read_back().at(0);
    EXPECT_GT(count_pixels(image, Rgb{255, 0, 0}), 100) << path_name(path);
    EXPECT_EQ(count_pixels(image, Rgb{0, 255, 0}), 0) << path_name(path);
  }
}

TEST_F(VkGeometry, TheVignetteDarkensTheCornersAndNotTheCentre) {
  renderer->set_cloud({});
  FrameDesc desc;
  desc.width = 80;
  desc.height = 60;
  desc.background = Rgb{200, 200, 200};
  int previous_corner = 256;
  for (float strength : {0.0f, 0.4f, 0.8f}) {
    desc.vignette = strength;
    renderer->draw(desc);
    const RgbImage image = renderer->read_back().at(0);
    EXPECT_EQ(image.at(40, 30), desc.background) << strength;
    EXPECT_EQ(image.at(40, 20), desc.background) << strength;  // inside the untouched radius
    for (const auto& [x, y] : {std::pair{0, 0}, std::pair{79, 0}, std::pair{0, 59}, std::pair{79, 59}}) {
      const int corner = image.at(x, y).r;
      if (strength == 0.0f) {
        EXPECT_EQ(corner, 200);
      } else {
        EXPECT_LT(corner, previous_corner) << strength;
        EXPECT_NEAR(corner, 200.0 * (1.0 - strength), 200.0 * strength * 0.15) << strength;  // nearly full strength
      }
    }
    previous_corner = image.at(0, 0).r;
  }
}

TEST_F(VkGeometry, HandJointsAppearInTheModesColour) {
  HandFrame hand;
  hand.active = true;
  // A flat hand 0.5 m ahead: joint i at x = -0.12 + 0.01 i.
  for (std::size_t i = 0; i < kJointCount; ++i) {
    hand.joints[i].position = Eigen::Vector3f(-0.12f + 0.01f * static_cast<float>(i), -0.05f, -0.5f);
    hand.joints[i].flags = location_flags::kPositionValid;
  }
  hand.joints[index_of(Joint::IndexTip)].flags = 0;  // invalid: not drawn, nor its one bone
  FrameDesc desc;
  desc.width = 128;
  desc.height = 96;
  renderer->set_cloud(cube_scene());
  desc.view.position = Eigen::Vector3f(0.0f, 1.2f, 3.0f);
  for (Mode mode : {Mode::Translation, Mode::Rotation, Mode::Fixed}) {
    const HandOverlay overlay = make_hand_overlay(hand, mode, Eigen::Isometry3f(Eigen::Translation3f(desc.view.position)));
    EXPECT_EQ(overlay.joints.size(), kJointCount - 1);
    EXPECT_EQ(overlay.bones.size(), hand_bones().size() - 1);
    desc.hand = overlay;
    renderer->draw(desc);
    const RgbImage image = renderer->read_back().at(0);
    const Rgb expected = mode_color(mode);
    const auto wrist = project_to_pixel(overlay.joints[index_of(Joint::Wrist)], desc.view, desc.lens, 128, 96);
    ASSERT_TRUE(wrist);
    EXPECT_EQ(image.at(static_cast<int>(wrist->x()), static_cast<int>(wrist->y())), expected) << mode_name(mode);
    EXPECT_GT(count_pixels(image, expected), 100) << mode_name(mode);
    for (Mode other : {Mode::Translation, Mode::Rotation, Mode::Fixed}) {
      if (other != mode) {
        EXPECT_EQ(count_pixels(image, mode_color(other)), 0) << mode_name(mode) << " vs " << mode_name(other);
      }
    }
  }
}

TEST_F(VkGeometry, StereoViewsDifferByTheExpectedParallax) {
  // Two points on the head's axis: at depth d a point shifts by f * ipd / d pixels between
  // the eyes (left eye sees it right of centre).
  FrameDesc desc;
  desc.width = 200;
  desc.height = 120;
  desc.stereo = true;
  desc.ipd_m = 0.064f;
  desc.point_radius_m = 0.004f;
  desc.view.position = Eigen::Vector3f(0.5f, 1.6f, -1.0f);
  desc.view.orientation = yaw(-20.0f);
  const float f = focal_length_px(desc.lens, desc.height);  // 60 px at 90 degrees
  EXPECT_FLOAT_EQ(f, 60.0f);
  const Rgb near_color{255, 255, 0}, far_color{0, 255, 255};
  render::PointCloud cloud;
  const Eigen::Vector3f near_point = desc.view.position + desc.view.orientation * Eigen::Vector3f(0.0f, 0.1f, -0.4f);
  const Eigen::Vector3f far_point = desc.view.position + desc.view.orientation * Eigen::Vector3f(0.0f, -0.2f, -1.6f);
  add_point(cloud, near_point.x(), near_point.y(), near_point.z(), near_color.r, near_color.g, near_color.b);
  add_point(cloud, far_point.x(), far_point.y(), far_point.z(), far_color.r, far_color.g, far_color.b);
  renderer->set_cloud(cloud);
  for (RasterPath path : kPaths) {
    desc.path = path;
    renderer->draw(desc);
    const std::vector<RgbImage> eyes = renderer->read_back();
    ASSERT_EQ(eyes.size(), 2u);
    for (const auto& [color, depth] : {std::pair{near_color, 0.4f}, std::pair{far_color, 1.6f}}) {
      const Eigen::Vector2f left = centroid(eyes[0], color), right = centroid(eyes[1], color);
      ASSERT_TRUE(left.allFinite() && right.allFinite()) << path_name(path) << " depth " << depth;
      EXPECT_NEAR(left.x() - right.x(), f * desc.ipd_m / depth, 1.0) << path_name(path) << " depth " << depth;
      EXPECT_GT(left.x(), 100.0f);
      EXPECT_LT(right.x(), 100.0f);
      EXPECT_NEAR(left.y(), right.y(), 0.01);  // parallel eyes: no vertical parallax
    }
  }
}

TEST_F(VkGeometry, WithoutInt64AtomicsTheComputeRequestFallsBackToPointList) {
  RendererOptions options;
  options.allow_compute_path = false;
  std::unique_ptr<Renderer> fallback = make_renderer(options);
  EXPECT_FALSE(fallback->compute_path_supported());
  const render::PointCloud cloud = cube_scene();
  fallback->set_cloud(cloud);
  renderer->set_cloud(cloud);
  FrameDesc desc;
  desc.width = 96;
  desc.height = 64;
  desc.view.position = Eigen::Vector3f(0.0f, 1.5f, 3.5f);
  desc.path = RasterPath::Compute;
  EXPECT_EQ(fallback->draw(desc).path, RasterPath::Points);
  desc.path = RasterPath::Points;
  renderer->draw(desc);
  const ImageDiff d = compare(fallback->read_back().at(0), renderer->read_back().at(0));
  EXPECT_EQ(d.max, 0);
}

TEST_F(VkGeometry, BadFrameDescriptionsAreRejected) {
  FrameDesc desc;
  desc.width = 0;
  EXPECT_THROW(renderer->draw(desc), std::invalid_argument);
  desc.width = 64;
  desc.view.orientation = Eigen::Quaternionf(0.0f, 0.0f, 0.0f, 0.0f);
  EXPECT_THROW(renderer->draw(desc), std::invalid_argument);
  desc.view.orientation = Eigen::Quaternionf::Identity();
  desc.vignette = 1.5f;
  EXPECT_THROW(renderer->draw(desc), std::invalid_argument);
  desc.vignette = 0.0f;
  desc.lens.near_m = 0.0f;
  EXPECT_THROW(renderer->draw(desc), std::invalid_argument);
}

}  // namespace
}  // namespace handloco::vulkan::testing
