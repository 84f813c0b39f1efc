// `handloco xr --headless`, the real binary, through Debian's OpenXR loader
// against the replay runtime, with XR_APILAYER_LUNARG_core_validation on.
// The pipe must see what `handloco replay` sees: same frames, same poses.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <csignal>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

#include "core/wall_map.hpp"
#include "handloco/io/capture_reader.hpp"
#include "handloco/learn/label_schedule.hpp"
#include "xr_app_support.hpp"
#include "xr_run.hpp"

namespace fs = std::filesystem;
using handloco::xr_test::run;
using handloco::xr_test::RunResult;

namespace {

using namespace handloco::xr_test;

// `handloco xr` run as `name` under `env` exits 1 and says `message` on stderr.
void expect_exit_1_saying(const std::string& name, const Env& env, const std::string& message) {
  const RunResult r = run_xr(name, env);
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find(message), std::string::npos) << r.err;
}

// The smallest view z (the most forward, OpenXR: -Z) of a trajectory.csv.
double most_forward_z(const fs::path& trajectory) {
  double z = std::numeric_limits<double>::infinity();
  for (const auto& row : read_csv(trajectory)) {
    if (!row[9].empty()) z = std::min(z, std::stod(row[9]));  // view_pz
  }
  return z;
}

}  // namespace

TEST(XrHeadless, TrajectoryEqualsReplayAtTheCapturesRate) {
  const std::string capture = session_capture().string();
  const RunResult r = run_xr("same_as_replay", xr_env(capture));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  expect_validated_clean(r);
  EXPECT_NE(r.out.find("xr: 288 frames from 'handloco replay runtime'"), std::string::npos) << r.out;
  // synth starts at t = 0; XrTime must be positive, so the runtime starts it at 1 s.
  const fs::path reference = replay("same_as_replay", capture);
  expect_same_trajectory(work_dir() / "same_as_replay/out/trajectory.csv", reference, 1'000'000'000);
  expect_same_summary(work_dir() / "same_as_replay/out/summary.json", reference.parent_path() / "summary.json");
}

TEST(XrHeadless, SummaryHasTheOperatorMeasures) {
  const RunResult r = run_xr("summary", xr_env(kDemo));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("summary.json"), std::string::npos) << r.out;
  const nlohmann::json s = read_json(work_dir() / "summary/out/summary.json");
  EXPECT_EQ(s["frames"].get<std::size_t>(), read_csv(work_dir() / "summary/out/trajectory.csv").size());
  // The demo engages both modes; each second is one mode's, and the raised arm's within the engaged ones.
  const double engaged = s["seconds_per_mode"]["translation"].get<double>() + s["seconds_per_mode"]["rotation"].get<double>();
  EXPECT_GT(engaged, 1.0);
  EXPECT_NEAR(engaged + s["seconds_per_mode"]["fixed"].get<double>(), s["duration_s"].get<double>(), 1e-6);
  EXPECT_GE(s["arm_raised_s"].get<double>(), 0.0);
  EXPECT_LE(s["arm_raised_s"].get<double>(), engaged + 1e-9);
  EXPECT_EQ(s["collisions"].get<int>(), 0);  // no map
  EXPECT_TRUE(s["homes"].is_number_integer());
  EXPECT_TRUE(s["false_activations"].is_null());  // no labels live
  EXPECT_EQ(s["runtime"], "handloco replay runtime");
  EXPECT_FALSE(s["interrupted"].get<bool>());
  EXPECT_FALSE(fs::exists(work_dir() / "summary/out/summary.json.tmp"));
}

TEST(XrHeadless, AGivenCloudIsTheCollisionMapAsInReplay) {
  // The wall across the demo's way (tests/core/wall_map.hpp, z = -0.6 m) and a 5x
  // translation gain: without the map the view goes through the wall; with it, xr
  // stops in front of it exactly as replay does.
  const fs::path inputs = work_dir() / "collision_inputs";
  fs::create_directories(inputs);
  {
    const auto points = handloco::test::wall_map_points();
    std::ofstream ply(inputs / "wall.ply");
    ply << "ply\nformat ascii 1.0\nelement vertex " << points.size()
        << "\nproperty float x\nproperty float y\nproperty float z\nend_header\n";
    for (const auto& p : points) ply << p.x() << ' ' << p.y() << ' ' << p.z() << '\n';
    std::ofstream(inputs / "gain5.json") << R"({"locomotion": {"translation_gain": 5}})" << '\n';
  }
  Env env = xr_env(kDemo);
  env["HANDLOCO_REPLAY_RATE"] = "45";
  const std::vector<std::string> gain = {"--config", (inputs / "gain5.json").string()};
  std::vector<std::string> walled = gain;
  walled.insert(walled.end(), {"--cloud", (inputs / "wall.ply").string()});

  const RunResult free_run = run_xr("collision_free", env, gain);
  ASSERT_EQ(free_run.exit_code, 0) << free_run.err;
  EXPECT_LT(most_forward_z(work_dir() / "collision_free/out/trajectory.csv"), handloco::test::kWallZ);

  const RunResult r = run_xr("collision", env, walled);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  expect_validated_clean(r);
  EXPECT_NE(r.out.find("xr: map "), std::string::npos) << r.out;
  const fs::path trajectory = work_dir() / "collision/out/trajectory.csv";
  // The eye (0.25 m about the head) stays out of the wall: its distance is held exactly by
  // CollisionPipe.DemoWithFiveTimesTheGainStopsInFrontOfTheWallAndPassesItWithoutTheMap. The
  // view's origin, checked here, sits off the eye by the head's offset turned with the view (the
  // demo's turn moved it 0.13 m nearer the wall than the eye in this run), so the bound is 0.1 m.
  EXPECT_GT(most_forward_z(trajectory), handloco::test::kWallZ + 0.1);
  const fs::path reference = replay("collision", kDemo, walled);
  expect_same_trajectory(trajectory, reference, 1'000'000'000);
  // Both count the demo's stop at the wall as a collision, the same ones.
  expect_same_summary(work_dir() / "collision/out/summary.json", reference.parent_path() / "summary.json");
  EXPECT_GE(read_json(work_dir() / "collision/out/summary.json")["collisions"].get<int>(), 1);
  EXPECT_EQ(read_json(work_dir() / "collision_free/out/summary.json")["collisions"].get<int>(), 0);
}

// Teleport and ground following (docs/locomotion.md) headless on the replay runtime: the
// scripted aim-hold-squeeze over a floor jumps once, and every frame, the ground column
// included, is replay's.
TEST(XrHeadless, TeleportAndGroundFollowingAreAsInReplay) {
  const fs::path inputs = work_dir() / "teleport_inputs";
  const fs::path floor = write_floor(inputs / "floor.ply");
  const fs::path capture = inputs / "teleport.capture.csv";
  const RunResult synth = run({kHandloco, "synth", "--script", "teleport", "--rate", "72", "--seed", "2", "--out",
                               capture.string()}, {}, inputs.string());
  ASSERT_EQ(synth.exit_code, 0) << synth.err;
  Env env = xr_env(capture.string());
  env["HANDLOCO_REPLAY_RATE"] = "72";
  const std::vector<std::string> args = {"--cloud", floor.string(), "--teleport", "--ground"};
  const RunResult r = run_xr("teleport", env, args);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  expect_validated_clean(r);
  EXPECT_EQ(read_json(work_dir() / "teleport/out/summary.json")["teleports"], 1);
  EXPECT_GT(read_json(work_dir() / "teleport/out/summary.json")["ground_followed_frames"].get<int>(), 300);
  const fs::path reference = replay("teleport", capture.string(), args);
  expect_same_trajectory(work_dir() / "teleport/out/trajectory.csv", reference, 1'000'000'000);
  expect_same_summary(work_dir() / "teleport/out/summary.json", reference.parent_path() / "summary.json");
}

TEST(XrHeadless, WatchingAMissingPathIsAClearError) {
  const RunResult r = run_xr("watch_missing", xr_env(kDemo), {"--cloud", (work_dir() / "no_maps").string(), "--watch"});
  EXPECT_EQ(r.exit_code, 1) << r.out << r.err;
  EXPECT_NE(r.err.find("no_maps: --watch: no such file or directory"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(work_dir() / "watch_missing" / "out" / "trajectory.csv"));
}

TEST(XrHeadless, SessionLifecycleEndsCleanlyAtEndOfCapture) {
  const RunResult r = run_xr("lifecycle", xr_env(session_capture().string()));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  expect_validated_clean(r);
  std::vector<std::string> states;
  std::stringstream s(r.err);
  for (std::string line; std::getline(s, line);) {
    const std::string prefix = "handloco xr: session ";
    if (line.rfind(prefix, 0) == 0) states.push_back(line.substr(prefix.size()));
  }
  const std::vector<std::string> expected = {"IDLE", "READY", "SYNCHRONIZED", "VISIBLE", "FOCUSED", "VISIBLE",
                                             "SYNCHRONIZED", "STOPPING", "IDLE", "EXITING"};
  EXPECT_EQ(states, expected) << r.err;
}

TEST(XrHeadless, DropoutsMatchReplayAndStayUnclassified) {
  // The bundled demo session: 45 Hz, with tracking dropouts of the right hand.
  Env env = xr_env(kDemo);
  env["HANDLOCO_REPLAY_RATE"] = "45";
  const RunResult r = run_xr("dropouts", env);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  expect_validated_clean(r);
  const fs::path xr = work_dir() / "dropouts/out/trajectory.csv";
  expect_same_trajectory(xr, replay("dropouts", kDemo), 1'000'000'000);
  std::size_t unclassified = 0;
  for (const auto& row : read_csv(xr)) unclassified += row[2].empty() ? 1 : 0;
  EXPECT_GT(unclassified, 0u) << "the demo's dropouts should leave frames unclassified";
}

TEST(XrHeadless, RecordingReplaysToTheSameTrajectory) {
  const std::string capture = session_capture().string();
  const fs::path record = work_dir() / "record" / "live.capture.csv";
  fs::remove_all(work_dir() / "record");
  fs::create_directories(work_dir() / "record");
  const RunResult r = run(
      {kHandloco, "xr", "--headless", "--model", kModel, "--out", (work_dir() / "record/out").string(), "--record",
       record.string()},
      xr_env(capture), (work_dir() / "record").string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto rows = handloco::read_capture(record);
  ASSERT_EQ(rows.size(), 2u * 288u);  // both hands, every frame
  EXPECT_EQ(rows.front().frame.t_ns, 1'000'000'000);
  EXPECT_TRUE(rows.front().head.has_value());
  // Replaying the recording walks the live path again: the XrTimes are kept.
  expect_same_trajectory(work_dir() / "record/out/trajectory.csv", replay("record", record.string()), 0);
}

TEST(XrHeadless, OtherRateInterpolatesAndStillEnds) {
  Env env = xr_env(session_capture().string());
  env["HANDLOCO_REPLAY_RATE"] = "144";
  const RunResult r = run_xr("rate144", env);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  expect_validated_clean(r);
  // 4 s of capture (last row at 287/72 s) at 144 Hz: frames 0..574.
  EXPECT_NE(r.out.find("xr: 575 frames"), std::string::npos) << r.out;
}

TEST(XrHeadless, MissingCaptureVariableIsAClearError) {
  Env env = xr_env("");
  env["HANDLOCO_REPLAY_CAPTURE"] = std::nullopt;
  // Without layers the runtime's XR_ERROR_RUNTIME_FAILURE reaches the app as is.
  Env bare = env;
  bare["XR_ENABLE_API_LAYERS"] = std::nullopt;
  const RunResult r = run_xr("no_capture", bare);
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("HANDLOCO_REPLAY_CAPTURE is not set"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("xrCreateInstance(&info, &instance_) failed: XR_ERROR_RUNTIME_FAILURE"), std::string::npos)
      << r.err;
  // Under core validation (1.0.20) the layer trips over the failed create and
  // the loader reports XR_ERROR_INITIALIZATION_FAILED instead: still exit 1,
  // still the runtime's message, never a crash.
  const RunResult v = run_xr("no_capture_validated", env);
  EXPECT_EQ(v.exit_code, 1);
  EXPECT_NE(v.err.find("HANDLOCO_REPLAY_CAPTURE is not set"), std::string::npos) << v.err;
  EXPECT_NE(v.err.find("xrCreateInstance"), std::string::npos) << v.err;
}

TEST(XrHeadless, UnreadableCaptureNamesTheFile) {
  expect_exit_1_saying("bad_capture", xr_env((work_dir() / "no_such.capture.csv").string()), "no_such.capture.csv");
}

TEST(XrHeadless, BadRateIsAClearError) {
  Env env = xr_env(session_capture().string());
  env["HANDLOCO_REPLAY_RATE"] = "fast";
  expect_exit_1_saying("bad_rate", env, "HANDLOCO_REPLAY_RATE='fast'");
}

TEST(XrHeadless, RuntimeWithoutHandTrackingIsRefused) {
  Env env = xr_env(session_capture().string());
  env["HANDLOCO_REPLAY_NO_HAND_TRACKING"] = "1";
  expect_exit_1_saying("no_hands", env, "does not offer XR_EXT_hand_tracking");
}

TEST(XrHeadless, NoRuntimeIsAClearError) {
  Env env = xr_env(session_capture().string());
  env["XR_RUNTIME_JSON"] = (work_dir() / "no_such_runtime.json").string();
  const RunResult r = run_xr("no_runtime", env);
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("XR_ERROR_RUNTIME_UNAVAILABLE"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("XR_RUNTIME_JSON"), std::string::npos) << r.err;
}

// --- interrupted recordings (docs/reliability.md) ---
// The bundled 30 s demo paced in real time, interrupted 1.5 s in: nothing
// recorded before the signal may be lost.
namespace {

struct Interrupted {
  RunResult run;
  fs::path record;
};

Interrupted record_and_interrupt(const std::string& name, int signal) {
  const fs::path dir = work_dir() / name;
  fs::remove_all(dir);
  fs::create_directories(dir);
  Env env = xr_env(kDemo);
  env["HANDLOCO_REPLAY_PACE"] = std::string("realtime");
  const fs::path record = dir / "live.capture.csv";
  RunResult r = run({kHandloco, "xr", "--headless", "--model", kModel, "--out", (dir / "out").string(), "--record",
                     record.string()},
                    env, dir.string(), {signal, 1500});
  return {std::move(r), record};
}

std::size_t rows_salvaged(const fs::path& path, std::int64_t* dropped) {
  handloco::CaptureReader reader(path);
  reader.set_salvage(true);
  std::size_t rows = 0;
  handloco::CaptureRow row;
  while (reader.next(row)) ++rows;
  *dropped = reader.dropped_rows();
  return rows;
}

}  // namespace

TEST(XrInterrupted, SigintAndSigtermEndTheSessionAndCommitEveryFrame) {
  for (const int signal : {SIGINT, SIGTERM}) {
    const Interrupted i = record_and_interrupt(signal == SIGINT ? "sigint" : "sigterm", signal);
    SCOPED_TRACE(signal == SIGINT ? "SIGINT" : "SIGTERM");
    EXPECT_EQ(i.run.exit_code, 0) << i.run.err;
    EXPECT_NE(i.run.err.find("interrupted: ending the session"), std::string::npos) << i.run.err;
    EXPECT_NE(i.run.err.find("session EXITING"), std::string::npos) << i.run.err;  // ran down, not killed
    ASSERT_TRUE(fs::exists(i.record)) << "the recording was not committed";
    EXPECT_FALSE(fs::exists(i.record.string() + ".partial"));
    // Committed and complete: readable without --salvage, both hands per frame,
    // about 1.5 s of the 45 Hz demo (not the whole 30 s).
    const auto rows = handloco::read_capture(i.record);
    EXPECT_EQ(rows.size() % 2, 0u);
    EXPECT_GT(rows.size(), 2u * 20);
    EXPECT_LT(rows.size(), 2u * 45 * 10);
    const auto trajectory = read_csv(work_dir() / (signal == SIGINT ? "sigint" : "sigterm") / "out/trajectory.csv");
    EXPECT_EQ(trajectory.size(), rows.size() / 2);
    // summary.json is committed on the same path, over the same frames.
    const nlohmann::json summary = read_json(work_dir() / (signal == SIGINT ? "sigint" : "sigterm") / "out/summary.json");
    EXPECT_EQ(summary["frames"].get<std::size_t>(), trajectory.size());
    EXPECT_TRUE(summary["interrupted"].get<bool>());
    expect_validated_clean(i.run);
  }
}

TEST(XrInterrupted, KillNineKeepsEveryFlushedFrameInThePartialFile) {
  const Interrupted i = record_and_interrupt("sigkill", SIGKILL);
  EXPECT_EQ(i.run.signal, SIGKILL);
  EXPECT_FALSE(fs::exists(i.record)) << "a killed recording must not look complete";
  const fs::path partial = i.record.string() + ".partial";
  ASSERT_TRUE(fs::exists(partial));
  // The recorder flushes every frame, so the file holds whole frames (a kill
  // in the middle of a write would leave one cut line, which --salvage drops).
  std::int64_t dropped = 0;
  const std::size_t rows = rows_salvaged(partial, &dropped);
  EXPECT_LE(dropped, 1);
  EXPECT_GT(rows, 2u * 20);
  EXPECT_LT(rows, 2u * 45 * 10);
}

namespace {

using namespace handloco::xr_test;

// The rotation segment of the demo is 9-14 s (assets/captures/demo.events.csv); the
// runtime flags both hands as doing the system gesture over 8.5-14.5 s. Without the
// core validation layer: Debian's 1.0.20 layer rejects the aim struct where the spec
// chains it (docs/xr.md).
TEST(XrHeadless, ASystemGestureHandDoesNotSteer) {
  Env env = xr_env(kDemo);
  env["HANDLOCO_REPLAY_RATE"] = "45";
  env["XR_ENABLE_API_LAYERS"] = std::nullopt;
  env["HANDLOCO_REPLAY_HAND_AIM"] = "1";
  const RunResult plain = run_xr("aim-plain", env);
  ASSERT_EQ(plain.exit_code, 0) << plain.err;
  env["HANDLOCO_REPLAY_SYSTEM_GESTURE"] = "8.5-14.5";
  const RunResult gesture = run_xr("aim-system-gesture", env);
  ASSERT_EQ(gesture.exit_code, 0) << gesture.err;
  const auto in_window = [](const std::vector<std::string>& row) {
    const double t = (std::stod(row[0]) - 1e9) * 1e-9;  // the demo starts at 0: XrTime 1 s
    return t >= 8.5 && t < 14.5;
  };
  std::size_t rotating_plain = 0, rotating_gesture = 0;
  for (const auto& row : read_csv(work_dir() / "aim-plain" / "out" / "trajectory.csv")) {
    if (in_window(row) && row[6] == "rotation") ++rotating_plain;
  }
  const auto rows = read_csv(work_dir() / "aim-system-gesture" / "out" / "trajectory.csv");
  std::vector<std::string> first_in_window;
  for (const auto& row : rows) {
    if (!in_window(row)) continue;
    if (row[6] == "rotation") ++rotating_gesture;
    if (first_in_window.empty()) first_in_window = row;
    for (std::size_t c = 7; c < 14; ++c) EXPECT_EQ(row[c], first_in_window[c]) << "the view moved at t_ns " << row[0];
  }
  EXPECT_GT(rotating_plain, 100u);  // the segment does rotate when the hand is free
  EXPECT_EQ(rotating_gesture, 0u);
}

TEST(XrHeadless, AGuidedRecordingLabelsTheScheduleAndTrainsAModel) {
  Env env = xr_env(kDemo);
  env["HANDLOCO_REPLAY_RATE"] = "45";
  const fs::path capture = work_dir() / "guided" / "guided.capture.csv";
  const RunResult r = run_xr("guided", env, {"--record", capture.string(), "--record-labelled", "--label-rounds", "1"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  expect_validated_clean(r);
  EXPECT_NE(r.out.find("guided recording complete"), std::string::npos) << r.out;
  EXPECT_EQ(count(r.err, "handloco xr: prompt "), 6u) << r.err;
  EXPECT_NE(r.err.find("prompt 1/6: MAKE A FIST (4 s)"), std::string::npos) << r.err;

  handloco::CaptureReader reader(capture);
  EXPECT_NE(reader.metadata().source->find("--record-labelled"), std::string::npos);
  const handloco::LabelSchedule schedule(handloco::LabelScheduleParams{1, 4.0, 2.0, 0.5});
  std::optional<std::int64_t> origin;
  std::map<std::string, int> labels;
  handloco::CaptureRow row;
  std::size_t rows = 0;
  while (reader.next(row)) {
    ++rows;
    if (!origin) origin = row.frame.t_ns;
    if (row.frame.hand == handloco::Hand::Left) {
      EXPECT_EQ(row.label, "") << "the other hand stays unlabelled";
      continue;
    }
    const auto cue = schedule.at(static_cast<double>(row.frame.t_ns - *origin) * 1e-9);
    ASSERT_TRUE(cue) << "a row past the schedule at " << row.frame.t_ns;
    EXPECT_EQ(row.label, cue->label) << row.frame.t_ns;
    ++labels[row.label];
  }
  EXPECT_EQ(rows, 2u * 810u);  // 18 s at 45 Hz, both hands
  for (const char* label : {"fist", "pointing", "unknown"}) EXPECT_NEAR(labels[label], 157, 1) << label;  // 3.5 s at 45 Hz

  // What it is for: fine-tuning the shipped model on the operator's own hand.
  const fs::path tuned = work_dir() / "guided" / "tuned.json";
  const RunResult train = run({kHandloco, "train", "--data", capture.string(), "--init", kModel, "--epochs", "3",
                               "--out", tuned.string()},
                              {}, (work_dir() / "guided").string());
  EXPECT_EQ(train.exit_code, 0) << train.out << train.err;
  EXPECT_TRUE(fs::exists(tuned));
}

}  // namespace
