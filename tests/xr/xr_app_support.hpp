#pragma once
// Shared by the tests that run the real `handloco xr` (test_xr_headless.cpp,
// test_xr_graphics.cpp): the environment that points the loader at the replay
// runtime with core validation, running the binary, and comparing trajectories
// and summaries.

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "support/test_output.hpp"
#include "xr_run.hpp"

namespace handloco::xr_test {

namespace fs = std::filesystem;
using Env = std::map<std::string, std::optional<std::string>>;

inline const std::string kHandloco = HANDLOCO_EXE;
inline const std::string kModel = std::string(HANDLOCO_SOURCE_DIR) + "/assets/models/gesture-pose.json";
inline const std::string kDemo = std::string(HANDLOCO_SOURCE_DIR) + "/assets/captures/demo.capture.csv";
// The running test's own output folder (tests/support/test_output.hpp): every
// run, recording and replay of a test lies below it.
inline fs::path work_dir() { return handloco::test::output_dir(); }

// The synthesized session: 4 s at 72 Hz, both hands (the runtime's default rate),
// made once per test in the test's own folder.
inline fs::path session_capture() {
  const fs::path p = work_dir() / "session.capture.csv";
  if (fs::exists(p)) return p;
  const RunResult r = run({kHandloco, "synth", "--sequence", "4", "--seed", "3", "--rate", "72", "--out", p.string()},
                          {}, (work_dir() / "synth").string());
  if (r.exit_code != 0) throw std::runtime_error("handloco synth failed: " + r.err);
  return p;
}

inline Env xr_env(const std::string& capture) {
  return {{"XR_RUNTIME_JSON", std::string(HANDLOCO_REPLAY_RUNTIME_JSON)},
          {"XR_ENABLE_API_LAYERS", std::string("XR_APILAYER_LUNARG_core_validation")},
          {"XR_API_LAYER_PATH", std::string(HANDLOCO_XR_LAYER_PATH)},
          {"HANDLOCO_REPLAY_CAPTURE", capture},
          {"HANDLOCO_REPLAY_RATE", std::nullopt},
          {"HANDLOCO_REPLAY_FRAMES_DIR", std::nullopt},
          {"HANDLOCO_REPLAY_NO_HAND_TRACKING", std::nullopt}};
}

// `handloco xr --headless ...` (headless = false: with graphics, XR_KHR_vulkan_enable2).
inline RunResult run_xr(const std::string& name, const Env& env, const std::vector<std::string>& extra = {},
                        bool headless = true) {
  const fs::path dir = work_dir() / name;
  fs::remove_all(dir);
  std::vector<std::string> argv = {kHandloco, "xr", "--model", kModel, "--out", (dir / "out").string()};
  if (headless) argv.insert(argv.begin() + 2, "--headless");
  argv.insert(argv.end(), extra.begin(), extra.end());
  return run(argv, env, dir.string());
}

// `handloco replay` of the same capture (with `extra` arguments), the reference for xr's trajectory.
inline fs::path replay(const std::string& name, const std::string& capture, const std::vector<std::string>& extra = {}) {
  const fs::path dir = work_dir() / name / "replay";
  std::vector<std::string> argv = {kHandloco, "replay", "--capture", capture, "--model", kModel, "--out", dir.string()};
  argv.insert(argv.end(), extra.begin(), extra.end());
  const RunResult r = run(argv, {}, dir.string());
  EXPECT_EQ(r.exit_code, 0) << r.err;
  return dir / "trajectory.csv";
}

// A floor of points, 5 cm apart, x in [-3, 3], z in [-8, 2], grey (ASCII PLY): the teleport's ground.
inline fs::path write_floor(const fs::path& path) {
  fs::create_directories(path.parent_path());
  std::ofstream ply(path);
  std::size_t n = 0;
  std::ostringstream body;
  for (int i = 0; i <= 120; ++i) {
    for (int k = 0; k <= 200; ++k) {
      body << -3.0 + 0.05 * i << " 0 " << 2.0 - 0.05 * k << " 170 170 170\n";
      ++n;
    }
  }
  ply << "ply\nformat ascii 1.0\nelement vertex " << n
      << "\nproperty float x\nproperty float y\nproperty float z\nproperty uchar red\nproperty uchar green"
         "\nproperty uchar blue\nend_header\n"
      << body.str();
  return path;
}

inline std::vector<std::vector<std::string>> read_csv(const fs::path& path) {
  std::ifstream in(path);
  std::vector<std::vector<std::string>> rows;
  std::string line;
  std::getline(in, line);  // header
  while (std::getline(in, line)) {
    std::vector<std::string> cells;
    std::stringstream s(line);
    std::string cell;
    while (std::getline(s, cell, ',')) cells.push_back(cell);
    if (!line.empty() && line.back() == ',') cells.emplace_back();
    rows.push_back(cells);
  }
  return rows;
}

// Same frames (t_ns shifted by the runtime's constant offset), same hand,
// gesture, mode, collision, home, teleport and ground flags, probabilities, view
// poses and orbit targets within 1e-5.
inline void expect_same_trajectory(const fs::path& xr, const fs::path& reference, std::int64_t expected_offset) {
  // kTrajectoryHeader's 21, or 38 with the robot's columns (--robot): its stamp and
  // stale flag exactly (the robot's clock is the session's, from its first frame in both).
  const auto a = read_csv(xr);
  const auto b = read_csv(reference);
  ASSERT_EQ(a.size(), b.size()) << xr << " vs " << reference;
  ASSERT_FALSE(a.empty());
  const std::size_t columns = b.front().size();
  ASSERT_TRUE(columns == 21 || columns == 38) << reference << ": " << columns << " columns";
  for (std::size_t i = 0; i < a.size(); ++i) {
    ASSERT_EQ(a[i].size(), columns);
    ASSERT_EQ(b[i].size(), columns);
    EXPECT_EQ(std::stoll(a[i][0]) - std::stoll(b[i][0]), expected_offset) << "row " << i;
    for (std::size_t c : {1u, 2u, 6u, 14u, 15u, 19u, 20u}) EXPECT_EQ(a[i][c], b[i][c]) << "row " << i << " column " << c;
    if (columns == 38) {
      for (std::size_t c : {21u, 23u}) EXPECT_EQ(a[i][c], b[i][c]) << "row " << i << " column " << c;
    }
    for (std::size_t c = 3; c < columns; ++c) {
      if (c == 6 || c == 14 || c == 15 || c == 21 || c == 23) continue;
      if (b[i][c].empty()) {
        EXPECT_TRUE(a[i][c].empty()) << "row " << i << " column " << c;
        continue;
      }
      ASSERT_FALSE(a[i][c].empty()) << "row " << i << " column " << c;
      EXPECT_NEAR(std::stod(a[i][c]), std::stod(b[i][c]), 1e-5) << "row " << i << " column " << c;
    }
  }
}

inline nlohmann::json read_json(const fs::path& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot open " + path.string());
  return nlohmann::json::parse(in);
}

// xr's summary.json against replay's of the same capture: the same time per
// mode (the runtime's time offset cancels) and the same counted events; the
// label-based keys null in xr (no labels live).
inline void expect_same_summary(const fs::path& xr, const fs::path& reference) {
  const nlohmann::json a = read_json(xr);
  const nlohmann::json b = read_json(reference);
  for (const char* mode : {"fixed", "translation", "rotation"}) {
    EXPECT_NEAR(a["seconds_per_mode"][mode].get<double>(), b["seconds_per_mode"][mode].get<double>(), 1e-6) << mode;
  }
  EXPECT_NEAR(a["arm_raised_s"].get<double>(), b["arm_raised_s"].get<double>(), 1e-6);
  for (const char* key : {"frames", "mode_switches", "collisions", "collision_limited_frames", "homes", "teleports"}) {
    EXPECT_EQ(a[key], b[key]) << key;
  }
  EXPECT_TRUE(a["false_activations"].is_null());
  EXPECT_TRUE(a["false_activations_per_min"].is_null());
}

inline std::size_t count(const std::string& text, const std::string& what) {
  std::size_t n = 0;
  for (auto at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}

inline void expect_validated_clean(const RunResult& r) {
  // The layer announces itself once it is loaded: proof that it checked the run.
  EXPECT_NE((r.out + r.err).find("Core Validation"), std::string::npos) << "the validation layer did not load:\n"
                                                                         << r.err;
  EXPECT_EQ(count(r.out + r.err, "VALID_ERROR"), 0u) << r.out << r.err;
}

}  // namespace handloco::xr_test
