// `handloco xr` with graphics, the real binary: XR_KHR_vulkan_enable2 through Debian's
// loader against the replay runtime on lavapipe, the OpenXR core validation layer and
// VK_LAYER_KHRONOS_validation on (`--vk-validation`: any message makes the exit code
// 1). The runtime writes the submitted frames as PNGs (HANDLOCO_REPLAY_FRAMES_DIR): one
// is checked against a golden image.

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

#include "handloco/io/png.hpp"
#include "support/png_reader.hpp"
#include "xr_app_support.hpp"

namespace {

using namespace handloco::xr_test;
using handloco::Rgb;
using handloco::RgbImage;

const std::string kScene = std::string(HANDLOCO_SOURCE_DIR) + "/assets/scenes/warehouse.ply";
const fs::path kGolden = fs::path(HANDLOCO_SOURCE_DIR) / "tests/xr/golden/xr_demo_frame_000600.png";

Env graphics_env(const fs::path& frames, int every) {
  Env env = xr_env(kDemo);
  env["HANDLOCO_REPLAY_RATE"] = "45";  // the demo's rate: every frame on a recorded row
  env["HANDLOCO_REPLAY_VIEW_SIZE"] = "96x64";
  env["HANDLOCO_REPLAY_FRAMES_DIR"] = frames.string();
  env["HANDLOCO_REPLAY_FRAMES_EVERY"] = std::to_string(every);
  env["HANDLOCO_REPLAY_STOP_AT"] = std::nullopt;
  env["VK_ICD_FILENAMES"] = std::string(HANDLOCO_LAVAPIPE_ICD);
  return env;
}

using handloco::test::read_png_rgb;

// The demo with its scene (voxelized to 5 cm: lavapipe at 96 x 64 per eye), every 300th
// frame written; shared by the tests below (one run, about 10 s on two cores).
struct GraphicsRun {
  RunResult result;
  fs::path out, frames;
};

const GraphicsRun& demo_run() {
  static const GraphicsRun run = [] {
    GraphicsRun r;
    r.frames = work_dir() / "graphics-demo" / "frames";
    fs::remove_all(r.frames.parent_path());
    r.result = run_xr("graphics-demo", graphics_env(r.frames, 300),
                      {"--cloud", kScene, "--voxel", "0.05", "--vk-validation"}, /*headless=*/false);
    r.out = work_dir() / "graphics-demo" / "out";
    return r;
  }();
  return run;
}

TEST(XrGraphics, DrawsEveryFrameOnTheRuntimesVulkanDeviceWithBothValidationLayersClean) {
  const GraphicsRun& r = demo_run();
  ASSERT_EQ(r.result.exit_code, 0) << r.result.out << r.result.err;
  expect_validated_clean(r.result);
  EXPECT_EQ(count(r.result.err, "Vulkan validation"), 0u) << r.result.err;
  EXPECT_NE(r.result.out.find("xr: 1350 frames drawn on llvmpipe"), std::string::npos) << r.result.out;
  EXPECT_NE(r.result.err.find("eye images 96x64 x 2 layers, VkFormat 43"), std::string::npos) << r.result.err;  // R8G8B8A8_SRGB
  for (int k = 0; k < 1350; k += 300) {
    char name[32];
    std::snprintf(name, sizeof name, "frame_%06d.png", k);
    const fs::path path = r.frames / name;
    ASSERT_TRUE(fs::exists(path)) << path;
    const RgbImage image = read_png_rgb(path);
    EXPECT_EQ(image.width(), 192);  // the two eyes side by side
    EXPECT_EQ(image.height(), 64);
  }
  EXPECT_FALSE(fs::exists(r.frames / "frame_000001.png"));
}

TEST(XrGraphics, DrawingChangesNothingInThePipe) {
  // The trajectory with graphics is the headless one's, frame for frame.
  const GraphicsRun& r = demo_run();
  ASSERT_EQ(r.result.exit_code, 0) << r.result.err;
  Env headless = xr_env(kDemo);
  headless["HANDLOCO_REPLAY_RATE"] = "45";
  const RunResult h = run_xr("graphics-headless-twin", headless);
  ASSERT_EQ(h.exit_code, 0) << h.err;
  expect_same_trajectory(r.out / "trajectory.csv", work_dir() / "graphics-headless-twin" / "out" / "trajectory.csv", 0);
}

TEST(XrGraphics, ASubmittedFrameMatchesItsGolden) {
  // Frame 600 (13.3 s): the operator rotating, hand orange, vignette on, both eyes.
  const GraphicsRun& r = demo_run();
  ASSERT_EQ(r.result.exit_code, 0) << r.result.err;
  const RgbImage actual = read_png_rgb(r.frames / "frame_000600.png");
  if (std::getenv("HANDLOCO_UPDATE_GOLDEN") != nullptr) {
    handloco::write_png(actual, kGolden);
    GTEST_SKIP() << "golden written: " << kGolden;
  }
  ASSERT_TRUE(fs::exists(kGolden)) << kGolden << " (HANDLOCO_UPDATE_GOLDEN=1 writes it)";
  const RgbImage expected = read_png_rgb(kGolden);
  ASSERT_EQ(actual.width(), expected.width());
  ASSERT_EQ(actual.height(), expected.height());
  int max = 0, differing = 0;
  double sum = 0.0;
  for (int y = 0; y < actual.height(); ++y) {
    for (int x = 0; x < actual.width(); ++x) {
      const Rgb a = actual.at(x, y), e = expected.at(x, y);
      const int d = std::max({std::abs(a.r - e.r), std::abs(a.g - e.g), std::abs(a.b - e.b)});
      max = std::max(max, d);
      sum += std::abs(a.r - e.r) + std::abs(a.g - e.g) + std::abs(a.b - e.b);
      differing += d > 0 ? 1 : 0;
    }
  }
  const double mean = sum / (3.0 * actual.width() * actual.height());
  // Same binary, same driver: the frame is reproducible; the slack is for another
  // lavapipe build's rounding.
  EXPECT_LE(mean, 1.0) << "max " << max << ", " << differing << " pixels differ";
  EXPECT_LE(differing, actual.width() * actual.height() / 50) << "max " << max << ", mean " << mean;
  // What the frame must show: the rotating hand's orange in each eye.
  for (int eye = 0; eye < 2; ++eye) {
    int orange = 0;
    for (int y = 0; y < actual.height(); ++y) {
      for (int x = eye * 96; x < eye * 96 + 96; ++x) orange += actual.at(x, y) == Rgb{255, 140, 0} ? 1 : 0;
    }
    EXPECT_GT(orange, 5) << "eye " << eye;
  }
}

TEST(XrGraphics, ASessionTheRuntimeStopsIsBegunAgainAndRunsToTheEnd) {
  // The headset taken off at 10 s and put back on: STOPPING -> IDLE -> READY -> begin.
  Env env = graphics_env(work_dir() / "graphics-restart" / "frames", 1000);
  env["HANDLOCO_REPLAY_STOP_AT"] = "10";
  const RunResult r = run_xr("graphics-restart", env, {"--cloud", "", "--vk-validation"}, /*headless=*/false);
  ASSERT_EQ(r.exit_code, 0) << r.out << r.err;
  expect_validated_clean(r);
  EXPECT_EQ(count(r.err, "session READY"), 2u) << r.err;
  EXPECT_EQ(count(r.err, "session STOPPING"), 2u) << r.err;
  EXPECT_EQ(count(r.err, "session EXITING"), 1u) << r.err;
  EXPECT_NE(r.out.find("restarted the session 1 time(s)"), std::string::npos) << r.out;
  // Every frame after the restart was stepped too, in time order.
  const auto rows = read_csv(work_dir() / "graphics-restart" / "out" / "trajectory.csv");
  ASSERT_GT(rows.size(), 1000u);
  for (std::size_t i = 1; i < rows.size(); ++i) ASSERT_LT(std::stoll(rows[i - 1][0]), std::stoll(rows[i][0])) << "row " << i;
}

int pixels_of(const RgbImage& image, Rgb color, int x0, int x1) {
  int n = 0;
  for (int y = 0; y < image.height(); ++y) {
    for (int x = x0; x < x1; ++x) n += image.at(x, y) == color ? 1 : 0;
  }
  return n;
}

TEST(XrGraphics, AGuidedRecordingShowsItsPromptsInBothEyes) {
  const fs::path frames = work_dir() / "graphics-guided" / "frames";
  Env env = graphics_env(frames, 100);
  env["HANDLOCO_REPLAY_VIEW_SIZE"] = "160x120";
  const fs::path capture = work_dir() / "graphics-guided" / "guided.capture.csv";
  const RunResult r = run_xr("graphics-guided", env,
                             {"--cloud", "", "--record", capture.string(), "--record-labelled", "--label-rounds", "1",
                              "--vk-validation"},
                             /*headless=*/false);
  ASSERT_EQ(r.exit_code, 0) << r.out << r.err;
  expect_validated_clean(r);
  // Frame 100 is 2.2 s in: MAKE A FIST (yellow); frame 200, 4.4 s: RELAX (blue).
  const RgbImage fist = read_png_rgb(frames / "frame_000100.png");
  const RgbImage relax = read_png_rgb(frames / "frame_000200.png");
  for (int eye = 0; eye < 2; ++eye) {
    EXPECT_GT(pixels_of(fist, Rgb{255, 235, 60}, eye * 160, eye * 160 + 160), 50) << "eye " << eye;
    EXPECT_EQ(pixels_of(fist, Rgb{120, 170, 255}, eye * 160, eye * 160 + 160), 0) << "eye " << eye;
    EXPECT_GT(pixels_of(relax, Rgb{120, 170, 255}, eye * 160, eye * 160 + 160), 30) << "eye " << eye;
  }
}

TEST(XrGraphics, AMissingCloudIsAClearError) {
  const RunResult r = run_xr("graphics-no-cloud", graphics_env(work_dir() / "graphics-no-cloud" / "frames", 1),
                             {"--cloud", (work_dir() / "nowhere.ply").string()}, /*headless=*/false);
  EXPECT_EQ(r.exit_code, 1) << r.out << r.err;
  EXPECT_NE(r.err.find("nowhere.ply"), std::string::npos) << r.err;
}

}  // namespace
