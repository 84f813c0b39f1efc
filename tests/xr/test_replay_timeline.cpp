// The replay runtime's view of a capture: what it answers between rows.

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

#include "capture_timeline.hpp"
#include "handloco/io/capture.hpp"
#include "support/test_output.hpp"

using namespace handloco;
using replay_runtime::CaptureTimeline;
using replay_runtime::interpolate_joint;

namespace {

constexpr std::uint32_t kAll = location_flags::kAll;

HandFrame frame_at(Hand hand, std::int64_t t, float x, float angle_rad, bool active = true) {
  HandFrame f;
  f.hand = hand;
  f.t_ns = t;
  f.active = active;
  for (auto& j : f.joints) {
    j.position = Eigen::Vector3f(x, 1.0f, -0.5f);
    j.orientation = Eigen::Quaternionf(Eigen::AngleAxisf(angle_rad, Eigen::Vector3f::UnitY()));
    j.radius = 0.01f;
    j.flags = active ? kAll : 0;
  }
  return f;
}

Pose head_at(double z) {
  Pose p;
  p.position = Eigen::Vector3d(0, 1.6, z);
  return p;
}

}  // namespace

TEST(ReplayTimeline, ExactRowTimeReturnsTheRowUnchanged) {
  const HandFrame a = frame_at(Hand::Right, 100, 0.1f, 0.2f);
  const HandFrame b = frame_at(Hand::Right, 200, 0.3f, 0.6f);
  const CaptureTimeline timeline({}, {a, b}, {});
  const HandFrame got = timeline.hand(Hand::Right, 200);
  EXPECT_TRUE(got.active);
  for (std::size_t j = 0; j < kJointCount; ++j) {
    EXPECT_EQ(got.joints[j].position, b.joints[j].position);
    EXPECT_EQ(got.joints[j].orientation.coeffs(), b.joints[j].orientation.coeffs());
    EXPECT_EQ(got.joints[j].flags, kAll);
  }
}

TEST(ReplayTimeline, BetweenRowsPositionsAreLinearAndOrientationsSlerped) {
  const CaptureTimeline timeline({}, {frame_at(Hand::Right, 100, 0.0f, 0.0f), frame_at(Hand::Right, 200, 1.0f, 1.0f)},
                                 {});
  const HandFrame got = timeline.hand(Hand::Right, 125);
  ASSERT_TRUE(got.active);
  EXPECT_EQ(got.t_ns, 125);
  const JointPose& wrist = got[Joint::Wrist];
  EXPECT_NEAR(wrist.position.x(), 0.25f, 1e-6f);
  EXPECT_NEAR(wrist.position.y(), 1.0f, 1e-6f);
  // A slerp turns at constant rate: a quarter of the way is a quarter of the angle.
  const Eigen::AngleAxisf turn(wrist.orientation);
  EXPECT_NEAR(turn.angle(), 0.25f, 1e-5f);
  EXPECT_NEAR(turn.axis().y(), 1.0f, 1e-5f);
  EXPECT_NEAR(wrist.orientation.norm(), 1.0f, 1e-6f);
  EXPECT_EQ(wrist.flags, kAll);
}

TEST(ReplayTimeline, AJointInvalidOnEitherSideStaysInvalid) {
  HandFrame a = frame_at(Hand::Left, 0, 0.0f, 0.0f);
  HandFrame b = frame_at(Hand::Left, 10, 1.0f, 0.5f);
  b[Joint::IndexTip].flags = location_flags::kOrientationValid | location_flags::kOrientationTracked;
  a[Joint::ThumbTip].flags = 0;
  const CaptureTimeline timeline({a, b}, {}, {});
  const HandFrame got = timeline.hand(Hand::Left, 5);
  EXPECT_FALSE(got[Joint::IndexTip].position_valid());
  EXPECT_TRUE(got[Joint::IndexTip].orientation_valid());
  EXPECT_EQ(got[Joint::ThumbTip].flags, 0u);
  EXPECT_EQ(got[Joint::Wrist].flags, kAll);
}

TEST(ReplayTimeline, TrackedBitsAreTheAndOfBothNeighbours) {
  JointPose a, b;
  a.flags = kAll;
  b.flags = location_flags::kPositionValid | location_flags::kOrientationValid;  // inferred, not tracked
  EXPECT_EQ(interpolate_joint(a, b, 0.5f).flags, b.flags);
}

TEST(ReplayTimeline, AnInactiveNeighbourMakesTheHandInactive) {
  const CaptureTimeline timeline(
      {}, {frame_at(Hand::Right, 0, 0, 0), frame_at(Hand::Right, 10, 0, 0, false), frame_at(Hand::Right, 20, 0, 0)},
      {});
  EXPECT_FALSE(timeline.hand(Hand::Right, 5).active);
  EXPECT_FALSE(timeline.hand(Hand::Right, 10).active);
  EXPECT_FALSE(timeline.hand(Hand::Right, 15).active);
  EXPECT_TRUE(timeline.hand(Hand::Right, 20).active);
  for (const auto& j : timeline.hand(Hand::Right, 15).joints) EXPECT_EQ(j.flags, 0u);
}

TEST(ReplayTimeline, OutsideTheCaptureAndForAnAbsentHandNothingIsTracked) {
  const CaptureTimeline timeline({}, {frame_at(Hand::Right, 100, 0, 0), frame_at(Hand::Right, 200, 0, 0)}, {});
  EXPECT_FALSE(timeline.hand(Hand::Right, 99).active);
  EXPECT_FALSE(timeline.hand(Hand::Right, 201).active);
  EXPECT_FALSE(timeline.hand(Hand::Left, 150).active);  // no rows of the left hand at all
  EXPECT_EQ(timeline.first_t_ns(), 100);
  EXPECT_EQ(timeline.last_t_ns(), 200);
}

TEST(ReplayTimeline, HeadIsInterpolatedAndUnknownOutside) {
  const CaptureTimeline timeline({}, {}, {{0, head_at(0.0)}, {100, head_at(-1.0)}});
  const auto mid = timeline.head(30);
  ASSERT_TRUE(mid.has_value());
  EXPECT_NEAR(mid->position.z(), -0.3, 1e-12);
  EXPECT_FALSE(timeline.head(101).has_value());
}

TEST(ReplayTimeline, UnknownRadiusStaysUnknown) {
  JointPose a, b;
  a.flags = b.flags = kAll;
  b.radius = 0.02f;  // a's is NaN: unknown
  EXPECT_TRUE(std::isnan(interpolate_joint(a, b, 0.5f).radius));
}

TEST(ReplayTimeline, LoadsACaptureAndPrefersTheRightHandsHead) {
  // Written by hand in capture CSV v1: two frames, both hands, different heads.
  const std::filesystem::path path = handloco::test::output_dir() / "two_frames.capture.csv";
  std::filesystem::create_directories(path.parent_path());
  {
    std::ofstream out(path);
    out << "# format: handloco-capture/1\n";
    const auto& columns = capture_columns();
    for (std::size_t i = 0; i < columns.size(); ++i) out << (i ? "," : "") << columns[i];
    out << '\n';
    for (int t : {0, 1000}) {
      for (const char* hand : {"left", "right"}) {
        const double z = std::string(hand) == "right" ? -1.0 : -2.0;
        out << t << ',' << hand << ",0,,0,1.6," << (t == 0 ? 0.0 : z) << ",0,0,0,1";
        for (std::size_t j = 0; j < kJointCount * kCaptureColumnsPerJoint; ++j) out << ',';
        out << '\n';
      }
    }
  }
  const CaptureTimeline timeline = CaptureTimeline::load(path);
  EXPECT_EQ(timeline.last_t_ns(), 1000);
  EXPECT_NEAR(timeline.head(1000)->position.z(), -1.0, 1e-12);
  EXPECT_NEAR(timeline.head(500)->position.z(), -0.5, 1e-12);
  EXPECT_FALSE(timeline.hand(Hand::Left, 500).active);
}
