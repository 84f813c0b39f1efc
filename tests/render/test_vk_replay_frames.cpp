// Frames along a replay (replay_frames.hpp): the eye and the hand go through the same
// world-from-tracking view as the pipe produced (math, no GPU), and a replay rendered on
// lavapipe shows the hand in the colour of the mode it was in at that step.

#include <gtest/gtest.h>

#include <cstdint>
#include <filesystem>
#include <numbers>
#include <vector>

#include "core/test_hands.hpp"
#include "handloco/io/capture_writer.hpp"
#include "handloco/replay/replay.hpp"
#include "handloco/robot/robot_track.hpp"
#include "handloco/vulkan/landing_marker.hpp"
#include "handloco/vulkan/robot_marker.hpp"
#include "handloco/vulkan/replay_frames.hpp"
#include "render/vk_test_support.hpp"
#include "support/png_reader.hpp"
#include "support/test_output.hpp"

namespace handloco::vulkan::testing {
namespace {

using handloco::test::StickPose;
using handloco::test::stick_hand;



TEST(ReplayFrames, TheEyeIsTheViewTimesTheHead) {
  StepResult step;
  step.view = handloco::test::pose_at({1.0, 0.0, -2.0}, Eigen::Quaterniond(Eigen::AngleAxisd(std::numbers::pi / 2, Eigen::Vector3d::UnitY())));
  const Pose head = handloco::test::pose_at({0.5, 1.5, 0.0});
  const ViewPose eye = eye_in_world(step, &head);
  // Yaw +90 degrees carries tracking +X onto world -Z.
  EXPECT_TRUE(eye.position.isApprox(Eigen::Vector3f(1.0f, 1.5f, -2.5f), 1e-5f)) << eye.position.transpose();
  EXPECT_NEAR(eye.orientation.angularDistance(step.view.orientation.cast<float>()), 0.0f, 1e-5f);
  // No head: a standing eye 1.6 m above the tracking origin.
  const ViewPose standing = eye_in_world(step, nullptr);
  EXPECT_TRUE(standing.position.isApprox(Eigen::Vector3f(1.0f, kDefaultEyeHeightM, -2.0f), 1e-5f));
}

TEST(ReplayFrames, TheHandIsPlacedByTheSameViewAndColouredByTheMode) {
  StepResult step;
  step.view = handloco::test::pose_at({0.0, 0.0, -3.0});
  step.mode = Mode::Rotation;
  step.vignette = 0.4;
  const HandFrame hand = stick_hand(StickPose::Fist, handloco::test::pose_at({0.1, 1.0, -0.3}), 0);
  const ReplayStep s{0, &hand, nullptr, step};
  const FrameDesc desc = replay_frame_desc(s, ReplayFrameOptions{});
  ASSERT_TRUE(desc.hand.has_value());
  EXPECT_EQ(desc.hand->color, mode_color(Mode::Rotation));
  const Eigen::Vector3f first = hand.joints[0].position + Eigen::Vector3f(0.0f, 0.0f, -3.0f);  // V: 3 m along -Z
  EXPECT_TRUE(desc.hand->joints.front().isApprox(first, 1e-5f));
  EXPECT_FLOAT_EQ(desc.vignette, 0.4f);
  const ReplayStep no_hand{0, nullptr, nullptr, step};
  EXPECT_FALSE(replay_frame_desc(no_hand, ReplayFrameOptions{}).hand.has_value());
}

TEST(ReplayFrames, TheArmedTeleportsRingAndTheBlinkGoIntoTheFrame) {
  StepResult step;
  step.view = handloco::test::pose_at({0.0, 0.0, -3.0});
  EXPECT_FALSE(replay_frame_desc(ReplayStep{0, nullptr, nullptr, step}, ReplayFrameOptions{}).landing.has_value());
  step.teleport_marker = Eigen::Vector3d(0.2, 0.0, -6.5);
  step.fade = 0.7;
  const FrameDesc desc = replay_frame_desc(ReplayStep{0, nullptr, nullptr, step}, ReplayFrameOptions{});
  ASSERT_TRUE(desc.landing.has_value());
  EXPECT_EQ(desc.landing->color, kLandingColor);
  EXPECT_TRUE(desc.landing->joints.front().isApprox(Eigen::Vector3f(0.2f, 0.01f, -6.5f), 1e-6f));  // on the floor, in the world
  EXPECT_EQ(desc.landing->bones.size(), static_cast<std::size_t>(kLandingSegments + 1));  // the ring and its post
  EXPECT_FLOAT_EQ(desc.fade, 0.7f);
}

TEST(ReplayFrames, TheRobotsFootprintHeadingAndToolGoIntoTheFrameGreyWhenStale) {
  StepResult step;
  EXPECT_TRUE(replay_frame_desc(ReplayStep{0, nullptr, nullptr, step}, ReplayFrameOptions{}).robot.empty());
  RobotObservation robot;
  robot.pose.base = handloco::test::pose_at({1.0, 0.0, -4.0});  // heading +X
  step.robot = robot;
  ReplayFrameOptions options;
  options.robot.footprint_length_m = 1.0;
  options.robot.footprint_width_m = 0.5;
  FrameDesc desc = replay_frame_desc(ReplayStep{0, nullptr, nullptr, step}, options);
  ASSERT_EQ(desc.robot.size(), 1u);  // no tool: the footprint and its arrow
  EXPECT_EQ(desc.robot[0].color, kRobotColor);
  ASSERT_EQ(desc.robot[0].bones.size(), 7u);  // four sides and a three-stroke arrow
  // A front corner: half the length ahead (+X), half the width to the left (−Z), 1 cm up.
  EXPECT_TRUE(desc.robot[0].bones[0].first.isApprox(Eigen::Vector3f(1.5f, 0.01f, -4.25f), 1e-6f))
      << desc.robot[0].bones[0].first.transpose();
  EXPECT_TRUE(desc.robot[0].bones[4].second.isApprox(Eigen::Vector3f(1.75f, 0.01f, -4.0f), 1e-6f));  // the arrow's tip
  robot.pose.tool = handloco::test::pose_at({1.3, 0.8, -4.0});
  robot.stale = true;
  step.robot = robot;
  desc = replay_frame_desc(ReplayStep{0, nullptr, nullptr, step}, options);
  ASSERT_EQ(desc.robot.size(), 4u);  // and the tool's three axes
  for (const HandOverlay& part : desc.robot) EXPECT_EQ(part.color, kRobotStaleColor);
  EXPECT_TRUE(desc.robot[3].bones[0].second.isApprox(Eigen::Vector3f(1.3f, 0.8f, -4.0f + kToolAxisM), 1e-6f));  // z
}

class VkReplayFrames : public VkTest {};

// A flat floor of grey points `step` apart, x in [-half_width, half_width), z in [near_z, 0), at height y.
render::PointCloud grey_floor(float half_width, float near_z, float y, float step, std::uint8_t grey) {
  render::PointCloud floor;
  for (float x = -half_width; x < half_width; x += step) {
    for (float z = near_z; z < 0.0f; z += step) floor.vertices.emplace_back(x, y, z, grey, grey, grey);
  }
  return floor;
}

// Small frames without EDL, every `every`-th step into dir/frames (made here).
ReplayFrameOptions small_frames(const std::filesystem::path& dir, int every) {
  ReplayFrameOptions options;
  options.dir = dir / "frames";
  options.every = every;
  options.width = 160;
  options.height = 120;
  options.edl = false;
  std::filesystem::create_directories(options.dir);
  return options;
}

// A replay with a robot trajectory file (`replay --robot FILE --render`'s path): the
// robot drawn along it, in its blue, the tool's axes, then grey once the file's last
// sample is older than robot.stale_ms; one frame against its golden image.
TEST_F(VkReplayFrames, AReplaysRobotIsDrawnFreshThenStaleAndMatchesItsGolden) {
  const auto dir = handloco::test::output_dir();
  std::vector<CaptureRow> rows;
  for (int i = 0; i < 90; ++i) {
    CaptureRow row;
    row.frame = stick_hand(StickPose::Flat, handloco::test::pose_at({0.1, 1.2, -0.3}), i * handloco::test::kFrameNs);
    row.head = handloco::test::pose_at({0.0, 1.6, 0.0}, Eigen::Quaterniond(Eigen::AngleAxisd(-0.45, Eigen::Vector3d::UnitX())));
    rows.push_back(row);
  }
  write_capture(dir / "session.capture.csv", CaptureMetadata{}, rows);
  // The robot 3 m ahead, driving left to right; samples for the first half second only.
  std::vector<RobotPose> samples;
  for (int k = 0; k <= 5; ++k) {
    RobotPose p;
    p.stamp_ns = k * 100'000'000LL;
    p.base = handloco::test::pose_at({-0.5 + 0.1 * k, 0.0, -3.0});
    p.tool = handloco::test::pose_at({-0.3 + 0.1 * k, 0.7, -3.0});
    samples.push_back(p);
  }
  renderer->set_cloud(grey_floor(3.0f, -8.0f, 0.0f, 0.05f, 120));
  ReplayFrameWriter writer(*renderer, small_frames(dir, 30));
  ReplayOptions options;
  options.capture = dir / "session.capture.csv";
  options.out_dir = dir / "out";
  options.pipeline.robot.stale_ms = 300.0;
  options.robot = std::make_shared<RobotTrackLink>(RobotTrack::from_samples(samples, true), "robot.csv", MapAxes::YUp,
                                                   options.pipeline.robot.stale_ms);
  options.on_step = [&](const ReplayStep& s) { writer(s); };
  run_replay(handloco::test::hand_built_model(), options);
  ASSERT_EQ(writer.files().size(), 3u);  // steps 0, 30 (0.42 s: fresh), 60 (0.83 s: stale)
  const RgbImage fresh = handloco::test::read_png_rgb(writer.files()[1]);
  const RgbImage stale = handloco::test::read_png_rgb(writer.files()[2]);
  EXPECT_GT(count_pixels(fresh, kRobotColor), 30);
  EXPECT_GT(count_pixels(fresh, Rgb{230, 50, 50}), 2);  // the tool's x axis
  EXPECT_EQ(count_pixels(stale, kRobotColor), 0);
  EXPECT_GT(count_pixels(stale, kRobotStaleColor), 30);
  expect_matches_golden("vk_replay_robot", fresh, 8, 0.5);
}

// The blink darkens the whole frame (fade 1: black); the ring is drawn in its green.
TEST_F(VkReplayFrames, TheBlinkDarkensTheFrameAndTheRingIsDrawn) {
  renderer->set_cloud(grey_floor(3.0f, -8.0f, 0.0f, 0.05f, 160));
  StepResult step;
  const Pose head = handloco::test::pose_at({0.0, 1.6, 0.0}, Eigen::Quaterniond(Eigen::AngleAxisd(-0.4, Eigen::Vector3d::UnitX())));
  ReplayFrameOptions options;
  options.width = 160;
  options.height = 120;
  options.edl = false;
  const auto draw = [&](const StepResult& s) {
    renderer->draw(replay_frame_desc(ReplayStep{0, nullptr, &head, s}, options));
    return renderer->read_back().at(0);
  };
  const RgbImage plain = draw(step);
  StepResult armed = step;
  armed.teleport_marker = Eigen::Vector3d(0.0, 0.0, -3.0);
  EXPECT_EQ(count_pixels(plain, kLandingColor), 0);
  EXPECT_GT(count_pixels(draw(armed), kLandingColor), 30);
  StepResult dark = step;
  dark.fade = 1.0;
  const RgbImage black = draw(dark);
  EXPECT_EQ(count_pixels(black, Rgb{0, 0, 0}), black.width() * black.height());
  EXPECT_LT(count_pixels(plain, Rgb{0, 0, 0}), plain.width() * plain.height() / 2);  // not black without the blink
}

TEST_F(VkReplayFrames, BadOptionsThrow) {
  ReplayFrameOptions every0;
  every0.every = 0;
  EXPECT_THROW(ReplayFrameWriter(*renderer, every0), std::invalid_argument);
  ReplayFrameOptions tiny;
  tiny.width = 8;
  EXPECT_THROW(ReplayFrameWriter(*renderer, tiny), std::invalid_argument);
}

// 0.5 s of a fist moving 10 cm (translation), then 0.5 s flat (fixed); the hand 0.3 m ahead
// and 0.2 m below a head at 1.2 m, so it is in view; a grey floor far below.
TEST_F(VkReplayFrames, AFrameDuringTranslationShowsTheHandInTheTranslationColour) {
  const auto dir = handloco::test::output_dir();
  std::vector<CaptureRow> rows;
  for (int i = 0; i < 72; ++i) {
    CaptureRow row;
    row.frame = stick_hand(i < 36 ? StickPose::Fist : StickPose::Flat, handloco::test::pose_at({0.1 * std::min(i, 35) / 35.0, 1.0, -0.3}),
                           i * handloco::test::kFrameNs);
    row.head = handloco::test::pose_at({0.0, 1.2, 0.0});
    rows.push_back(row);
  }
  write_capture(dir / "session.capture.csv", CaptureMetadata{}, rows);

  renderer->set_cloud(grey_floor(5.0f, -10.0f, -2.0f, 0.1f, 100));
  ReplayFrameWriter writer(*renderer, small_frames(dir, 10));
  ReplayOptions options;
  options.capture = dir / "session.capture.csv";
  options.out_dir = dir / "out";
  std::vector<Mode> modes;
  options.on_step = [&](const ReplayStep& s) {
    modes.push_back(s.step.mode);
    writer(s);
  };
  run_replay(handloco::test::hand_built_model(), options);

  // Steps 0, 10, ..., 70: eight frames, named by step.
  ASSERT_EQ(writer.files().size(), 8u);
  EXPECT_EQ(writer.files()[2].filename(), "frame_000020.png");
  ASSERT_EQ(modes[20], Mode::Translation);
  ASSERT_EQ(modes[60], Mode::Fixed);
  const RgbImage translating = handloco::test::read_png_rgb(writer.files()[2]);
  const RgbImage fixed = handloco::test::read_png_rgb(writer.files()[6]);
  EXPECT_GT(count_pixels(translating, mode_color(Mode::Translation)), 20);
  EXPECT_EQ(count_pixels(translating, mode_color(Mode::Fixed)), 0);
  EXPECT_GT(count_pixels(fixed, mode_color(Mode::Fixed)), 20);
  EXPECT_EQ(count_pixels(fixed, mode_color(Mode::Translation)), 0);
}

}  // namespace
}  // namespace handloco::vulkan::testing
