// `handloco xr` with graphics, the real binary: XR_KHR_vulkan_enable2 through Debian's
// loader against the replay runtime on lavapipe, the OpenXR core validation layer and
// VK_LAYER_KHRONOS_validation on (`--vk-validation`: any message makes the exit code
// 1). The runtime writes the submitted frames as PNGs (HANDLOCO_REPLAY_FRAMES_DIR): one
// is checked against a golden image.

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <functional>
#include <filesystem>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "handloco/io/png.hpp"
#include "handloco/render/cloud_loader.hpp"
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
  // The eye renderer draws the copy of the map the collision index was built from (app/cmd_xr.cpp
  // reads it once), downsampled in memory: the same points the loader gives at that voxel size.
  const std::size_t voxelized = handloco::render::load_point_cloud(kScene, {0.05f}).size();
  EXPECT_NE(r.result.err.find("handloco xr: drawing " + std::to_string(voxelized) + " points on"), std::string::npos)
      << voxelized << '\n' << r.result.err;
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

// A room of points about the demo's start (walls 3 m away, floor and ceiling, 5 cm
// apart, as ASCII PLY, in `color`): whatever the demo's finger points at, it hits a wall.
fs::path write_room(const fs::path& path, Rgb color = Rgb{255, 255, 255}) {
  std::vector<std::array<float, 3>> points;
  const auto face = [&](int axis, float at) {
    const int u = (axis + 1) % 3, v = (axis + 2) % 3;
    const float lo[3] = {-3.0f, 0.0f, -3.0f}, hi[3] = {3.0f, 3.0f, 3.0f};
    for (float a = lo[u]; a <= hi[u]; a += 0.05f) {
      for (float b = lo[v]; b <= hi[v]; b += 0.05f) {
        std::array<float, 3> p{};
        p[static_cast<std::size_t>(axis)] = at;
        p[static_cast<std::size_t>(u)] = a;
        p[static_cast<std::size_t>(v)] = b;
        points.push_back(p);
      }
    }
  };
  for (float at : {-3.0f, 3.0f}) face(0, at), face(2, at);
  for (float at : {0.0f, 3.0f}) face(1, at);
  fs::create_directories(path.parent_path());
  std::ofstream ply(path);
  ply << "ply\nformat ascii 1.0\nelement vertex " << points.size()
      << "\nproperty float x\nproperty float y\nproperty float z\nproperty uchar red\nproperty uchar green"
         "\nproperty uchar blue\nend_header\n";
  for (const auto& p : points) {
    ply << p[0] << ' ' << p[1] << ' ' << p[2] << ' ' << int{color.r} << ' ' << int{color.g} << ' ' << int{color.b}
        << '\n';
  }
  return path;
}

// Issue 14's xr test with a map: the orbit target is picked in the live app as in replay,
// drawn in both eyes (the cyan marker), and the trajectory with it equals replay's.
TEST(XrGraphics, WithAMapTheOrbitTargetIsPickedDrawnAndAsInReplay) {
  const fs::path dir = work_dir() / "graphics-orbit-inputs";  // run_xr makes "graphics-orbit" afresh
  const fs::path room = write_room(dir / "room.ply");
  std::ofstream(dir / "pointed.json") << R"({"locomotion": {"rotation_pivot": "pointed"}})" << '\n';
  const std::vector<std::string> args = {"--cloud", room.string(), "--config", (dir / "pointed.json").string()};
  std::vector<std::string> xr_args = args;
  xr_args.insert(xr_args.end(), {"--voxel", "0.05", "--vk-validation"});
  const RunResult r = run_xr("graphics-orbit", graphics_env(dir / "frames", 150), xr_args, /*headless=*/false);
  ASSERT_EQ(r.exit_code, 0) << r.out << r.err;
  expect_validated_clean(r);
  EXPECT_EQ(count(r.err, "Vulkan validation"), 0u) << r.err;
  // The rows with a target are the rotation rows (the demo points 9-14 s in), all one point.
  const auto rows = read_csv(work_dir() / "graphics-orbit" / "out" / "trajectory.csv");
  std::size_t with_target = 0;
  std::string first;
  for (const auto& row : rows) {
    ASSERT_EQ(row.size(), 21u);
    if (row[16].empty()) continue;
    EXPECT_EQ(row[6], "rotation");
    const std::string point = row[16] + "," + row[17] + "," + row[18];
    if (first.empty()) first = point;
    EXPECT_EQ(point, first);
    ++with_target;
  }
  EXPECT_GT(with_target, 100u);
  // Frame 600 (13.3 s, rotating): the marker in each eye.
  const RgbImage frame = read_png_rgb(dir / "frames" / "frame_000600.png");
  for (int eye = 0; eye < 2; ++eye) {
    EXPECT_GT(pixels_of(frame, Rgb{0, 220, 255}, eye * 96, eye * 96 + 96), 10) << "eye " << eye;
  }
  // Frame 150 (3.3 s, translating): no target, no marker.
  EXPECT_EQ(pixels_of(read_png_rgb(dir / "frames" / "frame_000150.png"), Rgb{0, 220, 255}, 0, 192), 0);
  expect_same_trajectory(work_dir() / "graphics-orbit" / "out" / "trajectory.csv",
                         replay("graphics-orbit", kDemo, args), 1'000'000'000);
}

std::vector<fs::path> sorted_pngs(const fs::path& dir);  // below, with the watch test

double mean_brightness(const RgbImage& image) {
  double sum = 0.0;
  for (int y = 0; y < image.height(); ++y)
    for (int x = 0; x < image.width(); ++x) sum += image.at(x, y).r + image.at(x, y).g + image.at(x, y).b;
  return sum / (3.0 * image.width() * image.height());
}

// Issue 31 in the live app, with graphics on the replay runtime: the scripted aim-hold-squeeze
// over a floor jumps once as replay does, the landing ring is drawn in both eyes while the aim
// is armed (and never before the hand points), and the blink darkens the frame to near black.
TEST(XrGraphics, TheTeleportsMarkerIsDrawnInBothEyesAndItJumpsAsInReplay) {
  const fs::path dir = work_dir() / "graphics-teleport-inputs";
  const fs::path floor = write_floor(dir / "floor.ply");
  const fs::path capture = dir / "teleport.capture.csv";
  const RunResult synth = run({kHandloco, "synth", "--script", "teleport", "--rate", "72", "--out", capture.string()},
                              {}, dir.string());
  ASSERT_EQ(synth.exit_code, 0) << synth.err;
  const fs::path frames = dir / "frames";
  fs::remove_all(frames);
  Env env = graphics_env(frames, 1);
  env["HANDLOCO_REPLAY_CAPTURE"] = capture.string();
  env["HANDLOCO_REPLAY_RATE"] = "72";  // the capture's rate: every frame on a recorded row
  const std::vector<std::string> args = {"--cloud", floor.string(), "--teleport"};
  std::vector<std::string> xr_args = args;
  xr_args.insert(xr_args.end(), {"--voxel", "0.05", "--vk-validation"});
  const RunResult r = run_xr("graphics-teleport", env, xr_args, /*headless=*/false);
  ASSERT_EQ(r.exit_code, 0) << r.out << r.err;
  expect_validated_clean(r);
  EXPECT_EQ(count(r.err, "Vulkan validation"), 0u) << r.err;
  EXPECT_EQ(read_json(work_dir() / "graphics-teleport" / "out" / "summary.json")["teleports"], 1);
  // Frames in order: the ring in both eyes for a stretch (armed), none in the first second (resting).
  const std::vector<fs::path> pngs = sorted_pngs(frames);
  ASSERT_GT(pngs.size(), 300u);
  int ringed = 0;
  std::vector<double> brightness;
  for (std::size_t i = 0; i < pngs.size(); ++i) {
    const RgbImage frame = read_png_rgb(pngs[i]);
    const int left = pixels_of(frame, Rgb{200, 90, 255}, 0, 96), right = pixels_of(frame, Rgb{200, 90, 255}, 96, 192);
    if (i < 72) {
      EXPECT_EQ(left + right, 0) << pngs[i];
    }
    ringed += left > 3 && right > 3 ? 1 : 0;
    brightness.push_back(mean_brightness(frame));
  }
  EXPECT_GT(ringed, 20);  // armed about 0.8 s: dozens of frames at 72 Hz
  std::vector<double> sorted = brightness;
  std::sort(sorted.begin(), sorted.end());
  EXPECT_LT(sorted.front(), 0.15 * sorted[sorted.size() / 2]);  // the blink's darkest frame
  std::printf("xr teleport: %zu frames, the ring in both eyes on %d, darkest %.1f against a median %.1f\n",
              pngs.size(), ringed, sorted.front(), sorted[sorted.size() / 2]);
  expect_same_trajectory(work_dir() / "graphics-teleport" / "out" / "trajectory.csv",
                         replay("graphics-teleport", capture.string(), args), 1'000'000'000);
}

// `--robot FILE` with graphics: the robot (3 m ahead, facing away, with a tool) drawn in
// both eyes on every frame while its pose is fresh, grey once the file's last sample is
// older than robot.stale_ms, and the recorded robot columns as replay's of the same capture.
TEST(XrGraphics, TheRobotIsDrawnInBothEyesFreshThenStaleAndRecordedAsInReplay) {
  const fs::path dir = work_dir() / "graphics-robot-inputs";
  const fs::path floor = write_floor(dir / "floor.ply");
  const fs::path robot = dir / "robot.csv";
  {
    std::ofstream out(robot);
    out << "t_s,x,y,z,qx,qy,qz,qw,tool_x,tool_y,tool_z,tool_qx,tool_qy,tool_qz,tool_qw\n";
    for (int k = 0; k <= 20; ++k) {  // 2 s at 10 Hz, heading -Z
      out << 0.1 * k << ",0,0," << -2.5 - 0.01 * k << ",0,0.7071068,0,0.7071068,0.2,0.6," << -2.9 - 0.01 * k
          << ",0,0,0,1\n";
    }
  }
  const fs::path frames = dir / "frames";
  fs::remove_all(frames);
  Env env = graphics_env(frames, 5);
  env["HANDLOCO_REPLAY_STOP_AT"] = "4";
  const std::vector<std::string> args = {"--cloud", floor.string(), "--robot", robot.string()};
  std::vector<std::string> xr_args = args;
  xr_args.insert(xr_args.end(), {"--voxel", "0.05", "--vk-validation"});
  const RunResult r = run_xr("graphics-robot", env, xr_args, /*headless=*/false);
  ASSERT_EQ(r.exit_code, 0) << r.out << r.err;
  expect_validated_clean(r);
  const auto summary = read_json(work_dir() / "graphics-robot" / "out" / "summary.json");
  EXPECT_GT(summary["robot"]["stale_frames"].get<int>(), 0);
  const std::vector<fs::path> pngs = sorted_pngs(frames);
  ASSERT_GT(pngs.size(), 20u);
  int fresh = 0, stale = 0;
  const Rgb blue{40, 170, 255}, grey{110, 110, 110};
  for (const fs::path& png : pngs) {
    const RgbImage frame = read_png_rgb(png);
    fresh += pixels_of(frame, blue, 0, 96) > 2 && pixels_of(frame, blue, 96, 192) > 2 ? 1 : 0;
    stale += pixels_of(frame, grey, 0, 96) > 2 && pixels_of(frame, grey, 96, 192) > 2 &&
                     pixels_of(frame, blue, 0, 192) == 0 ? 1 : 0;
  }
  std::printf("xr robot: %zu frames written, the robot fresh in both eyes on %d, stale on %d\n", pngs.size(), fresh, stale);
  EXPECT_GT(fresh, 10);  // 2 s fresh at 45 Hz, every 5th frame written
  EXPECT_GT(stale, 5);
  expect_same_trajectory(work_dir() / "graphics-robot" / "out" / "trajectory.csv",
                         replay("graphics-robot", kDemo, args), 1'000'000'000);
}

// Lit points of a room drawn in one colour: EDL and distance shade them, so what counts
// is the hue (the channel well above the other two), not the exact colour.
enum class Hue { Red, Green };
int pixels_of_hue(const RgbImage& image, Hue hue) {
  int n = 0;
  for (int y = 0; y < image.height(); ++y) {
    for (int x = 0; x < image.width(); ++x) {
      const Rgb p = image.at(x, y);
      const int main = hue == Hue::Red ? p.r : p.g, other = hue == Hue::Red ? p.g : p.r;
      n += main > 80 && main > 2 * other && main > 2 * p.b ? 1 : 0;
    }
  }
  return n;
}

// Issue 15's acceptance test: a running `handloco xr --watch` against the replay
// runtime (paced in real time) picks up a map dropped into the watched directory and
// draws it from the next frame on, and the frame that swaps it in is not late.
std::vector<fs::path> sorted_pngs(const fs::path& dir) {
  std::vector<fs::path> files;
  std::error_code error;  // a directory not made yet holds none
  for (const auto& entry : fs::directory_iterator(dir, error)) {
    if (entry.path().extension() == ".png") files.push_back(entry.path());  // not write_png's .tmp
  }
  std::sort(files.begin(), files.end());
  return files;
}

bool newest_shows_red(const std::vector<fs::path>& pngs) {
  return !pngs.empty() && pixels_of_hue(read_png_rgb(pngs.back()), Hue::Red) > 100;
}

// The robot's next map, dropped as a careful writer leaves it (a temporary name, renamed)
// once the frames written so far satisfy `ready` (checked every 20 ms, for at most 60 s):
// the drop follows what was drawn, however slowly a busy machine runs. Returns how many
// frames had been written then, each drawn before the drop.
std::size_t drop_map_when(const fs::path& frames, const fs::path& map, Rgb color,
                          const std::function<bool(const std::vector<fs::path>&)>& ready) {
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  std::vector<fs::path> pngs = sorted_pngs(frames);
  while (!ready(pngs) && std::chrono::steady_clock::now() < deadline) {
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
    pngs = sorted_pngs(frames);
  }
  write_room(fs::path(map.string() + ".tmp"), color);
  fs::rename(map.string() + ".tmp", map);
  return pngs.size();
}

// `handloco xr --watch` with graphics: a map dropped into the watched directory mid-session
// is swapped in and drawn, and the swap makes no frame late (bench/live-map/swap-check
// measures the same with 1 M and 10 M points).
TEST(XrGraphics, AMapDroppedIntoTheWatchedDirectoryIsDrawnWithNoLateFrame) {
  const fs::path maps = work_dir() / "watch-inputs" / "maps";
  const fs::path frames = work_dir() / "watch-frames";
  fs::create_directories(maps);
  const Rgb red{230, 40, 40}, green{40, 220, 60};
  write_room(maps / "0001.ply", red);
  Env env = graphics_env(frames, 9);
  env["HANDLOCO_REPLAY_CAPTURE"] = session_capture().string();  // 4 s
  env["HANDLOCO_REPLAY_PACE"] = "realtime";                   // 45 Hz: a PNG every 0.2 s
  // The first map is taken by the watcher too (after its settle time): drop the next once it is drawn.
  std::size_t before = 0;
  std::thread robot([&] { before = drop_map_when(frames, maps / "0002.ply", green, newest_shows_red); });
  const RunResult r = run_xr("graphics-watch", env, {"--cloud", maps.string(), "--watch", "--vk-validation"},
                             /*headless=*/false);
  robot.join();
  ASSERT_EQ(r.exit_code, 0) << r.out << r.err;
  expect_validated_clean(r);
  EXPECT_EQ(count(r.err, "Vulkan validation"), 0u) << r.err;
  EXPECT_EQ(count(r.err, "cloud: "), 2u) << r.err;  // the first map, then the dropped one
  EXPECT_NE(r.err.find("0002.ply (load "), std::string::npos) << r.err;
  EXPECT_NE(r.out.find("xr: 2 map swap(s)"), std::string::npos) << r.out;
  // The last frame written before the drop shows the red room, the last one only the green one.
  const std::vector<fs::path> files = sorted_pngs(frames);
  ASSERT_GT(before, 0u);
  ASSERT_GT(files.size(), before);
  const RgbImage early = read_png_rgb(files[before - 1]);
  const RgbImage late = read_png_rgb(files.back());
  EXPECT_GT(pixels_of_hue(early, Hue::Red), 100);
  EXPECT_EQ(pixels_of_hue(early, Hue::Green), 0);
  EXPECT_GT(pixels_of_hue(late, Hue::Green), 100);
  EXPECT_EQ(pixels_of_hue(late, Hue::Red), 0);
  // No late frame at the swap: its work fits the 22 ms frame, or, on a machine too busy for
  // any frame to, it is no outlier against this run's own frames (under three times the
  // median): a baseline from the same run, not a clock.
  const auto number_after = [&](const std::string& label) {
    const auto at = r.out.find(label);
    EXPECT_NE(at, std::string::npos) << label << " in " << r.out;
    return at == std::string::npos ? 1e9 : std::stod(r.out.substr(at + label.size()));
  };
  const double swap_ms = number_after("worst at a swap ");
  const double median_ms = number_after("frame work median ");
  EXPECT_LT(swap_ms, std::max(1000.0 / 45.0, 3.0 * median_ms)) << r.out;
  std::printf("%s", r.out.c_str());
}

// `handloco replay --render --watch --realtime`: the same live map in the offline replay,
// the capture stepped at its own pace; a map dropped into the watched directory 3 s in
// is drawn (and collided with) from the next step.
TEST(ReplayWatch, AMapDroppedIntoTheWatchedDirectoryIsDrawnFromTheNextStep) {
  const fs::path maps = work_dir() / "replay-watch-inputs" / "maps";
  fs::create_directories(maps);
  const Rgb red{230, 40, 40}, green{40, 220, 60};
  write_room(maps / "0001.ply", red);
  const fs::path frames = work_dir() / "replay-watch" / "frames";
  const fs::path capture = work_dir() / "replay-watch-inputs" / "eight.capture.csv";
  ASSERT_EQ(run({kHandloco, "synth", "--sequence", "8", "--seed", "3", "--rate", "72", "--out", capture.string()}, {},
                (work_dir() / "replay-watch-inputs").string())
                .exit_code,
            0);
  // Once the 3 s frame is written (files 0..18 at steps 0, 12, ..., 216; the replay's clock
  // starts with its Vulkan device, whenever that is ready) and the first map is drawn.
  std::size_t before = 0;
  std::thread robot([&] {
    before = drop_map_when(frames, maps / "0002.ply", green,
                           [](const std::vector<fs::path>& pngs) { return pngs.size() >= 19 && newest_shows_red(pngs); });
  });
  const fs::path out = work_dir() / "replay-watch";
  const RunResult r = run({kHandloco, "replay", "--capture", capture.string(), "--model", kModel, "--out",
                           (out / "out").string(), "--cloud", maps.string(), "--watch", "--realtime", "--render",
                           frames.string(), "--every", "12", "--size", "96x64"},
                          {{"VK_ICD_FILENAMES", std::string(HANDLOCO_LAVAPIPE_ICD)}}, out.string());
  robot.join();
  ASSERT_EQ(r.exit_code, 0) << r.out << r.err;
  EXPECT_EQ(count(r.err, "cloud: "), 2u) << r.err;
  EXPECT_NE(r.err.find("0002.ply (load "), std::string::npos) << r.err;
  const std::vector<fs::path> files = sorted_pngs(frames);
  ASSERT_EQ(files.size(), 48u);  // 576 steps of the 8 s session at 72 Hz, every 12th
  // Before the drop the first map; at the end only the green one.
  ASSERT_GE(before, 19u);
  EXPECT_GT(pixels_of_hue(read_png_rgb(files[before - 1]), Hue::Red), 100);
  EXPECT_EQ(pixels_of_hue(read_png_rgb(files[before - 1]), Hue::Green), 0);
  EXPECT_EQ(pixels_of_hue(read_png_rgb(files.back()), Hue::Red), 0);
}

TEST(XrGraphics, AMissingCloudIsAClearError) {
  const RunResult r = run_xr("graphics-no-cloud", graphics_env(work_dir() / "graphics-no-cloud" / "frames", 1),
                             {"--cloud", (work_dir() / "nowhere.ply").string()}, /*headless=*/false);
  EXPECT_EQ(r.exit_code, 1) << r.out << r.err;
  EXPECT_NE(r.err.find("nowhere.ply"), std::string::npos) << r.err;
}

}  // namespace
