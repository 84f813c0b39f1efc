// The Vulkan tests' fixture and image helpers (vk_test_support.hpp).

#include "vk_test_support.hpp"
#include "support/png_reader.hpp"
#include "support/test_output.hpp"

#include <algorithm>
#include <cstdlib>
#include <stdexcept>

namespace handloco::vulkan::testing {

namespace {

[[maybe_unused]] constexpr const char* kLavapipe = "/usr/share/vulkan/icd.d/lvp_icd.x86_64.json";

RendererOptions checked(RendererOptions options, const std::shared_ptr<std::vector<std::string>>& messages) {
#ifdef _WIN32
  // Wine's vulkan-1.dll offers no layers (vkEnumerateInstanceLayerProperties gives none), so
  // the Windows run draws unvalidated; the Linux builds run the same tests with the layer.
  options.validation = false;
#else
  options.validation = true;
#endif
  options.on_message = [messages](std::string_view message) { messages->emplace_back(message); };
  return options;
}

}  // namespace

void VkTest::SetUp() {
#ifndef _WIN32
  // The goldens are lavapipe's: pin the driver unless the caller chose one.
  if (std::getenv("VK_ICD_FILENAMES") == nullptr) {
    if (!std::filesystem::exists(kLavapipe)) GTEST_SKIP() << "lavapipe (" << kLavapipe << ") is not installed: mesa-vulkan-drivers";
    ::setenv("VK_ICD_FILENAMES", kLavapipe, 1);
  }
#endif
  try {
    renderer = std::make_unique<Renderer>(checked({}, messages));
  } catch (const VulkanUnavailable& error) {
    GTEST_SKIP() << "Vulkan is not usable here: " << error.what();
  }
#ifdef _WIN32
  // Under Wine, VK_ICD_FILENAMES belongs to the host's Vulkan loader and is not in the Windows
  // environment (cmake/windows/wine-run sets it there): check the device itself.
  if (renderer->device_name().find("llvmpipe") == std::string::npos) {
    GTEST_SKIP() << "the goldens are lavapipe's; this device is " << renderer->device_name();
  }
#endif
}

std::unique_ptr<Renderer> VkTest::make_renderer(RendererOptions options) {
  return std::make_unique<Renderer>(checked(std::move(options), messages));
}

void VkTest::TearDown() {
  renderer.reset();  // destruction is checked too
  EXPECT_TRUE(messages->empty()) << messages->size() << " validation message(s), the first:\n"
                                 << (messages->empty() ? "" : messages->front());
}

ImageDiff compare(const RgbImage& a, const RgbImage& b) {
  if (a.width() != b.width() || a.height() != b.height()) throw std::invalid_argument("compare: sizes differ");
  ImageDiff d;
  long long sum = 0;
  for (int y = 0; y < a.height(); ++y) {
    for (int x = 0; x < a.width(); ++x) {
      const Rgb p = a.at(x, y), q = b.at(x, y);
      const int dr = std::abs(p.r - q.r), dg = std::abs(p.g - q.g), db = std::abs(p.b - q.b);
      d.max = std::max({d.max, dr, dg, db});
      sum += dr + dg + db;
      if (dr + dg + db > 0) ++d.differing_pixels;
    }
  }
  d.mean = static_cast<double>(sum) / (3.0 * a.width() * a.height());
  return d;
}

RgbImage diff_image(const RgbImage& a, const RgbImage& b) {
  RgbImage out(a.width(), a.height(), colors::kBlack);
  const auto amp = [](int u, int v) { return static_cast<std::uint8_t>(std::min(255, 4 * std::abs(u - v))); };
  for (int y = 0; y < a.height(); ++y) {
    for (int x = 0; x < a.width(); ++x) {
      const Rgb p = a.at(x, y), q = b.at(x, y);
      out.set(x, y, Rgb{amp(p.r, q.r), amp(p.g, q.g), amp(p.b, q.b)});
    }
  }
  return out;
}

void save_failure(const std::string& name, const RgbImage& actual, const RgbImage& expected) {
  const std::filesystem::path dir = handloco::test::output_dir("failures");
  std::filesystem::create_directories(dir);
  write_png(actual, dir / (name + "-actual.png"));
  write_png(expected, dir / (name + "-expected.png"));
  if (actual.width() == expected.width() && actual.height() == expected.height()) {
    write_png(diff_image(actual, expected), dir / (name + "-diff.png"));
  }
  ADD_FAILURE() << name << ": images written to " << dir.string();
}

std::filesystem::path golden_path(const std::string& name) {
  return std::filesystem::path(HANDLOCO_SOURCE_DIR) / "tests/render/golden" / (name + ".png");
}

void expect_matches_golden(const std::string& name, const RgbImage& actual, int max_tolerance, double mean_tolerance) {
  const std::filesystem::path path = golden_path(name);
  const char* update = std::getenv("HANDLOCO_UPDATE_GOLDEN");
  if (update != nullptr && std::string(update) == "1") {
    std::filesystem::create_directories(path.parent_path());
    write_png(actual, path);
    std::cout << "golden written: " << path.string() << '\n';
    return;
  }
  if (!std::filesystem::exists(path)) {
    ADD_FAILURE() << path.string() << " is missing; regenerate with HANDLOCO_UPDATE_GOLDEN=1 (docs/rendering.md)";
    return;
  }
  const RgbImage golden = handloco::test::read_png_rgb(path);
  if (golden.width() != actual.width() || golden.height() != actual.height()) {
    save_failure(name, actual, golden);
    return;
  }
  const ImageDiff d = compare(actual, golden);
  if (d.max > max_tolerance || d.mean > mean_tolerance) {
    save_failure(name, actual, golden);
    ADD_FAILURE() << name << ": max " << d.max << " (tolerance " << max_tolerance << "), mean " << d.mean << " (tolerance "
                  << mean_tolerance << "), " << d.differing_pixels << " pixels differ";
  }
}

int count_pixels(const RgbImage& image, Rgb color, int tolerance) {
  int n = 0;
  for (int y = 0; y < image.height(); ++y) {
    for (int x = 0; x < image.width(); ++x) {
      const Rgb p = image.at(x, y);
      if (std::abs(p.r - color.r) <= tolerance && std::abs(p.g - color.g) <= tolerance && std::abs(p.b - color.b) <= tolerance) ++n;
    }
  }
  return n;
}

}  // namespace handloco::vulkan::testing
