#pragma once
// Shared by the Vulkan renderer's tests (test_vk_*.cpp): a fixture that renders on Mesa's
// lavapipe with VK_LAYER_KHRONOS_validation on and fails the test on any validation
// message; image comparison with tolerances; goldens under tests/render/golden/.

#include <gtest/gtest.h>

#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "handloco/io/png.hpp"
#include "handloco/vulkan/renderer.hpp"

namespace handloco::vulkan::testing {

// Creates the renderer; skips the test (GTEST_SKIP) when lavapipe, the loader or the
// validation layer is missing. Every validation message is collected; TearDown asserts none.
class VkTest : public ::testing::Test {
 protected:
  void SetUp() override;
  void TearDown() override;
  // A second renderer with the same checks (e.g. with the compute path disabled).
  std::unique_ptr<Renderer> make_renderer(RendererOptions options = {});

  std::unique_ptr<Renderer> renderer;
  std::shared_ptr<std::vector<std::string>> messages = std::make_shared<std::vector<std::string>>();
};

struct ImageDiff {
  int max = 0;        // largest per-channel difference
  double mean = 0.0;  // mean per-channel difference
  int differing_pixels = 0;
};
ImageDiff compare(const RgbImage& a, const RgbImage& b);
// |a - b| per channel, amplified x4, for looking at.
RgbImage diff_image(const RgbImage& a, const RgbImage& b);

// Writes <build>/test-output/<Suite.Name>/failures/<name>-{actual,expected,diff}.png.
void save_failure(const std::string& name, const RgbImage& actual, const RgbImage& expected);

// Compares with tests/render/golden/<name>.png (writes it instead when
// HANDLOCO_UPDATE_GOLDEN=1); on a mismatch saves the images and fails.
void expect_matches_golden(const std::string& name, const RgbImage& actual, int max_tolerance, double mean_tolerance);

std::filesystem::path golden_path(const std::string& name);

// Pixels whose colour is within `tolerance` per channel of `color`.
int count_pixels(const RgbImage& image, Rgb color, int tolerance = 0);

}  // namespace handloco::vulkan::testing
