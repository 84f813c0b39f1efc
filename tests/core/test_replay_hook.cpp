// ReplayOptions::on_step: the per-step hook that lets a caller (the renderer in
// `handloco replay --render`) follow the replay without core knowing about it.

#include <gtest/gtest.h>

#include <filesystem>
#include <stdexcept>
#include <vector>

#include "core/test_hands.hpp"
#include "handloco/io/capture_writer.hpp"
#include "handloco/replay/replay.hpp"
#include "support/test_output.hpp"

namespace handloco {
namespace {

using test::StickPose;
using test::stick_hand;



std::filesystem::path scratch(const std::string& name) { return test::output_dir(name); }

// 0.5 s of a right fist moving 10 cm along +X, then 0.5 s flat; the left hand idle and flat;
// the head at 1.6 m on the right hand's rows only.
std::filesystem::path write_session(const std::filesystem::path& dir) {
  std::vector<CaptureRow> rows;
  for (int i = 0; i < 72; ++i) {
    const std::int64_t t = i * test::kFrameNs;
    CaptureRow right;
    right.frame = stick_hand(i < 36 ? StickPose::Fist : StickPose::Flat, test::pose_at({0.1 * std::min(i, 35) / 35.0, 1.0, -0.3}), t);
    right.head = test::pose_at({0.0, 1.6, 0.0});
    CaptureRow left;
    left.frame = stick_hand(StickPose::Flat, test::pose_at({-0.2, 1.0, -0.3}), t, Hand::Left);
    rows.push_back(right);
    rows.push_back(left);
  }
  const auto path = dir / "session.capture.csv";
  write_capture(path, CaptureMetadata{}, rows);
  return path;
}

struct Seen {
  std::int64_t t_ns;
  bool has_hand;
  Hand hand;
  Eigen::Vector3d wrist;
  bool has_head;
  Mode mode;
  Eigen::Vector3d view;
};

TEST(ReplayHook, CalledOncePerStepInOrderWithTheLocomotionHandsFrameHeadAndResult) {
  const auto dir = scratch("order");
  ReplayOptions options;
  options.capture = write_session(dir);
  options.out_dir = dir / "out";
  std::vector<Seen> seen;
  options.on_step = [&](const ReplayStep& s) {
    seen.push_back({s.t_ns, s.hand != nullptr, s.hand ? s.hand->hand : Hand::Left,
                    s.hand ? Eigen::Vector3d(s.hand->joints[0].position.cast<double>()) : Eigen::Vector3d::Zero(),
                    s.head != nullptr, s.step.mode, s.step.view.position});
  };
  const nlohmann::json summary = run_replay(test::hand_built_model(), options);

  ASSERT_EQ(seen.size(), 72u);
  EXPECT_EQ(summary["frames"], 72);
  for (std::size_t i = 0; i < seen.size(); ++i) {
    EXPECT_EQ(seen[i].t_ns, static_cast<std::int64_t>(i) * test::kFrameNs);
    ASSERT_TRUE(seen[i].has_hand);
    EXPECT_EQ(seen[i].hand, Hand::Right);  // the locomotion hand's frame, not the left one
    EXPECT_TRUE(seen[i].has_head);
  }
  EXPECT_EQ(seen[10].mode, Mode::Translation);
  EXPECT_EQ(seen[60].mode, Mode::Fixed);
  // The view the hook sees is the one the pipe produced: it followed the fist 10 cm along +X.
  EXPECT_NEAR(seen[35].view.x(), 0.1, 1e-3);
  EXPECT_NEAR(seen[71].view.x(), seen[35].view.x(), 1e-9);
  EXPECT_NEAR(seen[35].wrist.x(), 0.1, 1e-3);
}

TEST(ReplayHook, AnExceptionFromTheHookEndsTheReplayWithoutCommittingOutputs) {
  const auto dir = scratch("throws");
  ReplayOptions options;
  options.capture = write_session(dir);
  options.out_dir = dir / "out";
  int calls = 0;
  options.on_step = [&](const ReplayStep&) {
    if (++calls == 5) throw std::runtime_error("renderer failed");
  };
  EXPECT_THROW(run_replay(test::hand_built_model(), options), std::runtime_error);
  EXPECT_EQ(calls, 5);
  EXPECT_FALSE(std::filesystem::exists(dir / "out" / "trajectory.csv"));
  EXPECT_FALSE(std::filesystem::exists(dir / "out" / "summary.json"));
}

TEST(ReplayHook, WithoutAHookTheReplayIsUnchanged) {
  const auto dir = scratch("none");
  ReplayOptions options;
  options.capture = write_session(dir);
  options.out_dir = dir / "out";
  EXPECT_EQ(run_replay(test::hand_built_model(), options)["frames"], 72);
}

}  // namespace
}  // namespace handloco
