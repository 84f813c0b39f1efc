// The per-frame pipe and offline replay, end to end on stick hands and a
// hand-built model (tests/core/test_hands.hpp), plus real Quest poses.

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <numbers>
#include <sstream>

#include "core/shared_data.hpp"
#include "core/test_hands.hpp"
#include "handloco/io/capture_reader.hpp"
#include "handloco/io/capture_writer.hpp"
#include "handloco/io/input_error.hpp"
#include "handloco/pipe/pipeline.hpp"
#include "handloco/replay/replay.hpp"
#include "handloco/replay/trajectory_writer.hpp"
#include "support/test_output.hpp"

namespace handloco {
namespace {

using test::StickPose;
using test::stick_hand;



Eigen::Quaterniond yaw(double degrees) {
  return Eigen::Quaterniond(Eigen::AngleAxisd(degrees * std::numbers::pi / 180.0, Eigen::Vector3d::UnitY()));
}

class PipelineTest : public ::testing::Test {
 protected:
  Pipeline pipeline{test::hand_built_model(), "hand-built"};
};

TEST_F(PipelineTest, FistHeldWhileTheWristMovesTranslatesTheViewByTheDisplacement) {
  const Eigen::Vector3d start(0.1, 1.2, -0.3);
  pipeline.step(stick_hand(StickPose::Fist, test::pose_at(start), 0));
  EXPECT_EQ(pipeline.last().mode, Mode::Translation);
  EXPECT_TRUE(pipeline.last().classified);
  EXPECT_GT(pipeline.last().probabilities[0], 0.7f);
  // The wrist moves 10 cm forward (-Z) in tracking space over 10 frames.
  for (int i = 1; i <= 10; ++i) {
    pipeline.step(stick_hand(StickPose::Fist, test::pose_at(start + Eigen::Vector3d(0, 0, -0.01 * i)), i * test::kFrameNs));
  }
  const Pose& view = pipeline.last().view;
  EXPECT_NEAR(view.position.x(), 0.0, 1e-6);
  EXPECT_NEAR(view.position.y(), 0.0, 1e-6);
  EXPECT_NEAR(view.position.z(), -0.1, 1e-6);
  EXPECT_NEAR(view.orientation.angularDistance(Eigen::Quaterniond::Identity()), 0.0, 1e-9);
}

TEST_F(PipelineTest, PointingWhileTheWristYawsRotatesTheView) {
  const Eigen::Vector3d wrist(0.0, 1.0, -0.3);
  pipeline.step(stick_hand(StickPose::Pointing, test::pose_at(wrist), 0));
  EXPECT_EQ(pipeline.last().mode, Mode::Rotation);
  for (int i = 1; i <= 30; ++i) {
    pipeline.step(stick_hand(StickPose::Pointing, test::pose_at(wrist, yaw(i)), i * test::kFrameNs));
  }
  EXPECT_NEAR(pipeline.last().view.orientation.angularDistance(yaw(30)), 0.0, 1e-5);
  EXPECT_NEAR(pipeline.last().view.position.norm(), 0.0, 1e-12);
}

TEST_F(PipelineTest, FlatHandKeepsTheViewBitExactlyStill) {
  pipeline.step(stick_hand(StickPose::Fist, test::pose_at({0, 1, 0}), 0));
  pipeline.step(stick_hand(StickPose::Fist, test::pose_at({0.05, 1, 0}), test::kFrameNs));
  const Pose held = pipeline.last().view;
  for (int i = 2; i < 500; ++i) {
    const double wander = 0.1 * std::sin(i * 0.1);
    pipeline.step(stick_hand(StickPose::Flat, test::pose_at({wander, 1 + wander, -wander}, yaw(40 * wander)), i * test::kFrameNs));
    ASSERT_EQ(pipeline.last().mode, Mode::Fixed);
    ASSERT_EQ(pipeline.last().view.position, held.position);
    ASSERT_EQ(pipeline.last().view.orientation.coeffs(), held.orientation.coeffs());
  }
}

TEST_F(PipelineTest, InactiveOrBrokenHandIsFixedAndUnclassified) {
  pipeline.step(stick_hand(StickPose::Fist, test::pose_at({0, 1, 0}), 0));
  HandFrame lost = stick_hand(StickPose::Fist, test::pose_at({0.2, 1, 0}), test::kFrameNs);
  lost.active = false;
  pipeline.step(lost);
  EXPECT_FALSE(pipeline.last().classified);
  EXPECT_EQ(pipeline.last().features, FeatureStatus::HandInactive);
  EXPECT_EQ(pipeline.last().mode, Mode::Fixed);
  EXPECT_EQ(pipeline.last().view.position, Eigen::Vector3d::Zero());

  HandFrame broken = stick_hand(StickPose::Fist, test::pose_at({0.3, 1, 0}), 2 * test::kFrameNs);
  broken[Joint::IndexTip].position.x() = std::numeric_limits<float>::quiet_NaN();
  pipeline.step(broken);
  EXPECT_FALSE(pipeline.last().classified);
  EXPECT_EQ(pipeline.last().mode, Mode::Fixed);
  EXPECT_TRUE(pipeline.last().view.position.allFinite());
}

TEST_F(PipelineTest, LeftHandIsClassifiedLikeItsMirrorImage) {
  for (StickPose pose : {StickPose::Fist, StickPose::Pointing, StickPose::Flat}) {
    Pipeline left(test::hand_built_model(), "hand-built");
    Pipeline right(test::hand_built_model(), "hand-built");
    const Pose wrist = test::pose_at({0.1, 1.0, -0.2}, yaw(20));
    left.step(stick_hand(pose, wrist, 0, Hand::Left));
    right.step(stick_hand(pose, wrist, 0, Hand::Right));
    EXPECT_EQ(left.last().gesture, right.last().gesture);
    for (int c = 0; c < 3; ++c) {
      EXPECT_NEAR(left.last().probabilities[c], right.last().probabilities[c], 1e-6);
    }
  }
}

TEST(PipelineModel, NeedsFistPointingAndUnknownClasses) {
  GestureModel model = test::hand_built_model();
  model.classes = {"fist", "pointing", "other"};
  try {
    Pipeline pipeline(model, "odd.json");
    FAIL() << "expected InputError";
  } catch (const InputError& error) {
    EXPECT_NE(std::string(error.what()).find("odd.json"), std::string::npos);
    EXPECT_NE(std::string(error.what()).find("'unknown'"), std::string::npos);
  }
}

// --- replay ---

std::filesystem::path scratch(const std::string& name) { return test::output_dir(name); }

CaptureRow row_of(HandFrame frame, std::string label) {
  CaptureRow row;
  row.frame = frame;
  row.label = std::move(label);
  return row;
}

// 1 s fist moving 20 cm right, 1 s flat, 1 s pointing; left hand idle flat throughout.
std::vector<CaptureRow> scripted_session() {
  std::vector<CaptureRow> rows;
  for (int i = 0; i < 216; ++i) {
    const std::int64_t t = i * test::kFrameNs;
    StickPose pose = i < 72 ? StickPose::Fist : (i < 144 ? StickPose::Flat : StickPose::Pointing);
    const double dx = i < 72 ? 0.2 * i / 71.0 : 0.2;
    const char* label = i < 72 ? "fist" : (i < 144 ? "unknown" : "pointing");
    rows.push_back(row_of(stick_hand(pose, test::pose_at({dx, 1.0, -0.3}), t, Hand::Right), label));
    rows.push_back(row_of(stick_hand(StickPose::Flat, test::pose_at({-0.2, 1.0, -0.3}), t, Hand::Left), ""));
  }
  rows[10].label = "excluded";  // a right-hand row
  return rows;
}

std::vector<std::string> read_lines(const std::filesystem::path& path) {
  std::ifstream in(path);
  std::vector<std::string> lines;
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

TEST(Replay, WritesTrajectoryAndSummary) {
  const auto dir = scratch("writes");
  CaptureMetadata metadata;
  metadata.space = "stage";
  write_capture(dir / "session.capture.csv", metadata, scripted_session());

  ReplayOptions options;
  options.capture = dir / "session.capture.csv";
  options.model = "hand-built";
  options.out_dir = dir / "out";
  const nlohmann::json summary = run_replay(test::hand_built_model(), options);

  const auto lines = read_lines(dir / "out" / "trajectory.csv");
  ASSERT_EQ(lines.size(), 1u + 216u);
  EXPECT_EQ(lines[0], kTrajectoryHeader);
  EXPECT_EQ(lines[1].rfind("0,right,fist,", 0), 0u) << lines[1];
  EXPECT_NE(lines[1].find(",translation,"), std::string::npos);
  EXPECT_NE(lines[100].find(",unknown,"), std::string::npos);
  EXPECT_NE(lines[100].find(",fixed,"), std::string::npos);
  EXPECT_NE(lines[200].find(",pointing,"), std::string::npos);
  EXPECT_NE(lines[200].find(",rotation,"), std::string::npos);
  // The last row's view: translated 20 cm along +X, not rotated (the wrist never turned).
  std::stringstream last(lines.back());
  std::vector<std::string> cells;
  for (std::string cell; std::getline(last, cell, ',');) cells.push_back(cell);
  // No collision, no home, no orbit target, no teleport, no ground following: the last seven cells.
  EXPECT_TRUE(lines.back().ends_with(",0,0,,,,0,0")) << lines.back();
  ASSERT_EQ(cells.size(), 21u);
  EXPECT_NEAR(std::stod(cells[7]), 0.2, 1e-6);
  EXPECT_NEAR(std::stod(cells[13]), 1.0, 1e-9);

  std::ifstream summary_file(dir / "out" / "summary.json");
  const nlohmann::json written = nlohmann::json::parse(summary_file);
  EXPECT_EQ(written, summary);
  EXPECT_EQ(summary["frames"], 216);
  EXPECT_EQ(summary["hand"], "right");
  EXPECT_EQ(summary["mode_switches"], 3);  // fixed→translation at start, →fixed, →rotation
  EXPECT_NEAR(summary["seconds_per_mode"]["translation"].get<double>(), 72 * test::kFrameNs * 1e-9, 1e-9);
  EXPECT_NEAR(summary["seconds_per_mode"]["fixed"].get<double>(), 72 * test::kFrameNs * 1e-9, 1e-9);
  EXPECT_NEAR(summary["seconds_per_mode"]["rotation"].get<double>(), 71 * test::kFrameNs * 1e-9, 1e-9);
  EXPECT_EQ(summary["excluded_frames"], 1);
  EXPECT_EQ(summary["labelled_frames"], 215);
  EXPECT_DOUBLE_EQ(summary["labels"]["accuracy"].get<double>(), 1.0);
  const auto confusion = summary["labels"]["confusion"];
  EXPECT_EQ(confusion[0][0], 71);  // fist frames less the excluded one
  EXPECT_EQ(confusion[1][1], 72);
  EXPECT_EQ(confusion[2][2], 72);
  EXPECT_EQ(confusion[0][1], 0);

  options.hand = Hand::Left;
  options.out_dir = dir / "left";
  const nlohmann::json left = run_replay(test::hand_built_model(), options);
  EXPECT_EQ(left["frames"], 216);
  EXPECT_EQ(left["mode_switches"], 0);
  EXPECT_EQ(left["labelled_frames"], 0);
  EXPECT_FALSE(left.contains("labels"));
}

TEST(Replay, UnknownLabelIsAnErrorNamingTheLineAndNoOutputIsLeft) {
  const auto dir = scratch("badlabel");
  auto rows = scripted_session();
  rows[6].label = "thumbs_up";  // right hand, frame 3
  write_capture(dir / "bad.capture.csv", {}, rows);
  ReplayOptions options;
  options.capture = dir / "bad.capture.csv";
  options.out_dir = dir / "out";
  try {
    run_replay(test::hand_built_model(), options);
    FAIL() << "expected InputError";
  } catch (const InputError& error) {
    // Line 1 is `# format`, line 2 the header (the writer adds no other metadata
    // here), so row 6 (0-based) is line 9.
    EXPECT_EQ(error.line(), 9) << error.what();
    EXPECT_NE(std::string(error.what()).find("thumbs_up"), std::string::npos);
  }
  EXPECT_FALSE(std::filesystem::exists(dir / "out" / "trajectory.csv"));
  EXPECT_FALSE(std::filesystem::exists(dir / "out" / "trajectory.csv.tmp"));
  EXPECT_FALSE(std::filesystem::exists(dir / "out" / "summary.json"));
}

TEST(Replay, NoFramesOfTheChosenHandIsAnError) {
  const auto dir = scratch("nohand");
  std::vector<CaptureRow> rows;
  for (int i = 0; i < 5; ++i) rows.push_back(row_of(stick_hand(StickPose::Fist, test::pose_at({0, 1, 0}), i, Hand::Left), ""));
  write_capture(dir / "left_only.capture.csv", {}, rows);
  ReplayOptions options;
  options.capture = dir / "left_only.capture.csv";
  options.out_dir = dir / "out";
  EXPECT_THROW(run_replay(test::hand_built_model(), options), InputError);
  EXPECT_FALSE(std::filesystem::exists(dir / "out" / "summary.json"));
}

TEST(Replay, RealQuestPosesThroughTheHandBuiltModel) {
  HANDLOCO_REQUIRE_SHARED(test::kQuestPoses);
  CaptureReader reader(test::shared_path(test::kQuestPoses));
  Pipeline pipeline(test::hand_built_model(), "hand-built");
  CaptureRow row;
  int fists = 0, points = 0;
  while (reader.next(row)) {
    const StepResult& step = pipeline.step(row.frame);
    ASSERT_TRUE(step.classified) << "line " << reader.line();
    if (row.label == "fist") {
      EXPECT_EQ(step.mode, Mode::Translation) << "line " << reader.line();
      ++fists;
    } else if (row.label == "pointing") {
      EXPECT_EQ(step.mode, Mode::Rotation) << "line " << reader.line();
      ++points;
    }
    // space: wrist — the wrist never moves, so neither does the view.
    EXPECT_EQ(step.view.position, Eigen::Vector3d::Zero());
  }
  EXPECT_EQ(fists, 2);
  EXPECT_EQ(points, 2);
}

}  // namespace
}  // namespace handloco
