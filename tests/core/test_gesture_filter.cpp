// The gesture filter on probability streams built here (hysteresis, dwell,
// quality gate, resume, time robustness), then in the pipe: tracking loss
// (a 0.5 s dropout while the hand moved 20 cm must not move the view) and
// handedness (left, right, either).

#include "handloco/pipe/gesture_filter.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <new>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "core/gesture_sequences.hpp"
#include "core/test_hands.hpp"
#include "handloco/io/capture_writer.hpp"
#include "handloco/pipe/config.hpp"
#include "handloco/pipe/pipeline.hpp"
#include "handloco/replay/replay.hpp"
#include "support/test_output.hpp"

namespace handloco {
namespace {

constexpr std::int64_t kMs = 1'000'000;

constexpr std::array<float, 3> kFist{0.9f, 0.05f, 0.05f};
constexpr std::array<float, 3> kPoint{0.05f, 0.9f, 0.05f};
constexpr std::array<float, 3> kUnknown{0.05f, 0.05f, 0.9f};

GestureFilterParams on(double dwell_ms = 40.0) {
  GestureFilterParams p;
  p.enabled = true;
  p.enter_probability = 0.7;  // the stick fist through the hand-built model is 0.79
  p.exit_probability = 0.4;
  p.dwell_ms = dwell_ms;
  p.exit_dwell_ms = 0.0;
  p.resume_window_ms = 500.0;
  return p;
}

GestureEvidence lost_at(std::int64_t t_ns, FeatureStatus status = FeatureStatus::HandInactive) {
  GestureEvidence e;
  e.t_ns = t_ns;
  e.features = status;
  return e;
}

// ---------------------------------------------------------------- disabled

TEST(GestureFilterOff, IsTheArgmaxRuleGatedByFeaturesOnly) {
  GestureFilter f;  // disabled by default: the reference design
  EXPECT_EQ(f.update(evidence_of(0, kFist)).mode, Mode::Translation);
  EXPECT_EQ(f.update(evidence_of(test::kFrameNs, {0.4f, 0.35f, 0.25f})).mode, Mode::Translation);  // argmax, no threshold
  EXPECT_EQ(f.update(evidence_of(2 * test::kFrameNs, kPoint)).mode, Mode::Rotation);
  EXPECT_EQ(f.update(evidence_of(3 * test::kFrameNs, kUnknown)).mode, Mode::Fixed);
  EXPECT_EQ(f.update(lost_at(4 * test::kFrameNs, FeatureStatus::MissingJoints)).state, FilterState::Gated);
  const GestureDecision& back = f.update(evidence_of(5 * test::kFrameNs, kFist));
  EXPECT_EQ(back.mode, Mode::Translation);
  EXPECT_TRUE(back.reacquired);
}

// ---------------------------------------------------------------- dwell

TEST(GestureFilterDwell, EngagesOnlyAfterTheDwell) {
  // dwell 40 ms at 72 Hz (13.9 ms a frame): the candidate starts on frame 0;
  // frames 1, 2 add 13.9 ms each (27.8 ms), frame 3 reaches 41.7 ms >= 40: engaged.
  GestureFilter f(on(40.0));
  for (int i = 0; i < 3; ++i) {
    const GestureDecision& d = f.update(evidence_of(i * test::kFrameNs, kFist));
    EXPECT_EQ(d.mode, Mode::Fixed) << i;
    EXPECT_EQ(d.state, FilterState::Candidate) << i;
  }
  EXPECT_EQ(f.update(evidence_of(3 * test::kFrameNs, kFist)).mode, Mode::Translation);
  EXPECT_EQ(f.last().state, FilterState::Engaged);
}

TEST(GestureFilterDwell, AnInterruptionRestartsTheDwell) {
  GestureFilter f(on(40.0));
  f.update(evidence_of(0, kFist));
  f.update(evidence_of(test::kFrameNs, kFist));
  f.update(evidence_of(2 * test::kFrameNs, {0.6f, 0.3f, 0.1f}));  // below enter: candidate gone
  EXPECT_EQ(f.last().state, FilterState::Idle);
  for (int i = 3; i < 6; ++i) EXPECT_EQ(f.update(evidence_of(i * test::kFrameNs, kFist)).mode, Mode::Fixed) << i;
  EXPECT_EQ(f.update(evidence_of(6 * test::kFrameNs, kFist)).mode, Mode::Translation);
}

TEST(GestureFilterDwell, ZeroDwellEngagesAtOnce) {
  GestureFilter f(on(0.0));
  EXPECT_EQ(f.update(evidence_of(0, kPoint)).mode, Mode::Rotation);
}

TEST(GestureFilterDwell, APassingPoseNeverEngages) {
  // A fist shape for 2 frames (28 ms) between unknowns, as a hand passes
  // through it: under the 40 ms dwell, so never a mode.
  GestureFilter f(on(40.0));
  std::int64_t t = 0;
  for (int cycle = 0; cycle < 100; ++cycle) {
    for (int i = 0; i < 5; ++i, t += test::kFrameNs) ASSERT_EQ(f.update(evidence_of(t, kUnknown)).mode, Mode::Fixed);
    for (int i = 0; i < 3; ++i, t += test::kFrameNs) ASSERT_EQ(f.update(evidence_of(t, kFist)).mode, Mode::Fixed);
  }
}

// ---------------------------------------------------------------- hysteresis

TEST(GestureFilterHysteresis, ProbabilityHoveringAtEnterDoesNotToggle) {
  GestureFilter f(on(0.0));
  f.update(evidence_of(0, kFist));
  ASSERT_EQ(f.last().mode, Mode::Translation);
  for (int i = 1; i < 500; ++i) {
    const float p = i % 2 ? 0.69f : 0.71f;  // around enter, far above exit
    ASSERT_EQ(f.update(evidence_of(i * test::kFrameNs, {p, 0.1f, 0.9f - p})).mode, Mode::Translation) << i;
  }
  // At exit it still holds; just below exit it ends.
  EXPECT_EQ(f.update(evidence_of(500 * test::kFrameNs, {0.4f, 0.3f, 0.3f})).mode, Mode::Translation);
  EXPECT_EQ(f.update(evidence_of(501 * test::kFrameNs, {0.39f, 0.3f, 0.31f})).mode, Mode::Fixed);
}

TEST(GestureFilterHysteresis, SwitchingGesturesGoesThroughFixedAndDwells) {
  GestureFilter f(on(40.0));
  std::int64_t t = 0;
  for (int i = 0; i < 4; ++i, t += test::kFrameNs) f.update(evidence_of(t, kFist));
  ASSERT_EQ(f.last().mode, Mode::Translation);
  // Pointing: the fist drops below exit at once (fixed), pointing dwells 40 ms.
  EXPECT_EQ(f.update(evidence_of(t, kPoint)).mode, Mode::Fixed);
  t += test::kFrameNs;
  for (int i = 0; i < 2; ++i, t += test::kFrameNs) EXPECT_EQ(f.update(evidence_of(t, kPoint)).mode, Mode::Fixed);
  EXPECT_EQ(f.update(evidence_of(t, kPoint)).mode, Mode::Rotation);
}

TEST(GestureFilterHysteresis, ExitDwellRidesOutABriefDip) {
  GestureFilterParams p = on(0.0);
  p.exit_dwell_ms = 30.0;
  GestureFilter f(p);
  f.update(evidence_of(0, kFist));
  // Two frames below exit (the first starts the clock, the second is at 13.9 ms): still engaged.
  EXPECT_EQ(f.update(evidence_of(test::kFrameNs, kUnknown)).mode, Mode::Translation);
  EXPECT_EQ(f.update(evidence_of(2 * test::kFrameNs, kUnknown)).mode, Mode::Translation);
  EXPECT_EQ(f.update(evidence_of(3 * test::kFrameNs, kFist)).mode, Mode::Translation);  // back: the clock resets
  for (int i = 4; i <= 6; ++i) EXPECT_EQ(f.update(evidence_of(i * test::kFrameNs, kUnknown)).mode, Mode::Translation);
  EXPECT_EQ(f.update(evidence_of(7 * test::kFrameNs, kUnknown)).mode, Mode::Fixed);  // 41.7 ms >= 30
}

TEST(GestureFilterHysteresis, UnknownNeverEngages) {
  GestureFilter f(on(0.0));
  for (int i = 0; i < 1000; ++i) {
    ASSERT_EQ(f.update(evidence_of(i * test::kFrameNs, {0.3f, 0.3f, 0.4f})).mode, Mode::Fixed);
  }
}

// ---------------------------------------------------------------- quality gate

TEST(GestureFilterGate, UnusableFramesAreFixed) {
  for (FeatureStatus status : {FeatureStatus::HandInactive, FeatureStatus::MissingJoints, FeatureStatus::NonFinite}) {
    GestureFilter f(on(0.0));
    f.update(evidence_of(0, kFist));
    GestureEvidence e = lost_at(test::kFrameNs, status);
    e.probabilities = kFist;  // whatever they say, they are not read
    const GestureDecision& d = f.update(e);
    EXPECT_EQ(d.mode, Mode::Fixed);
    EXPECT_EQ(d.state, FilterState::Gated);
  }
}

TEST(GestureFilterGate, LowConfidenceFlagIsFixed) {
  GestureFilter f(on(0.0));
  f.update(evidence_of(0, kFist));
  GestureEvidence e = evidence_of(test::kFrameNs, kFist);
  e.low_confidence = true;
  EXPECT_EQ(f.update(e).mode, Mode::Fixed);
  EXPECT_EQ(f.last().state, FilterState::Gated);
}

TEST(GestureFilterGate, ShortLossResumesAtOnceWithReacquiredSet) {
  GestureFilter f(on(40.0));
  std::int64_t t = 0;
  for (int i = 0; i < 5; ++i, t += test::kFrameNs) f.update(evidence_of(t, kFist));
  ASSERT_EQ(f.last().mode, Mode::Translation);
  for (int i = 0; i < 20; ++i, t += test::kFrameNs) ASSERT_EQ(f.update(lost_at(t)).mode, Mode::Fixed);  // 278 ms
  const GestureDecision& d = f.update(evidence_of(t, {0.5f, 0.2f, 0.3f}));  // above exit, below enter
  EXPECT_EQ(d.mode, Mode::Translation);
  EXPECT_TRUE(d.reacquired);
  EXPECT_TRUE(d.resumed);
  EXPECT_FALSE(f.update(evidence_of(t + test::kFrameNs, kFist)).reacquired);
}

TEST(GestureFilterGate, LongLossNeedsANewDwell) {
  GestureFilter f(on(40.0));
  std::int64_t t = 0;
  for (int i = 0; i < 5; ++i, t += test::kFrameNs) f.update(evidence_of(t, kFist));
  for (int i = 0; i < 60; ++i, t += test::kFrameNs) f.update(lost_at(t));  // 833 ms > 500 ms window
  const GestureDecision& d = f.update(evidence_of(t, kFist));
  EXPECT_EQ(d.mode, Mode::Fixed);
  EXPECT_TRUE(d.reacquired);
  EXPECT_FALSE(d.resumed);
  EXPECT_EQ(d.state, FilterState::Candidate);
}

TEST(GestureFilterGate, ADifferentGestureAfterLossDoesNotResume) {
  GestureFilter f(on(40.0));
  std::int64_t t = 0;
  for (int i = 0; i < 5; ++i, t += test::kFrameNs) f.update(evidence_of(t, kFist));
  for (int i = 0; i < 5; ++i, t += test::kFrameNs) f.update(lost_at(t));
  EXPECT_EQ(f.update(evidence_of(t, kPoint)).mode, Mode::Fixed);  // pointing must dwell
}

// ---------------------------------------------------------------- time

TEST(GestureFilterTime, RepeatedTimestampsNeverCompleteADwell) {
  GestureFilter f(on(40.0));
  for (int i = 0; i < 1000; ++i) ASSERT_EQ(f.update(evidence_of(5 * kMs, kFist)).mode, Mode::Fixed) << i;
}

TEST(GestureFilterTime, BackwardsTimeCountsNothing) {
  GestureFilter f(on(40.0));
  f.update(evidence_of(1000 * kMs, kFist));
  for (int i = 1; i < 100; ++i) ASSERT_EQ(f.update(evidence_of((1000 - i) * kMs, kFist)).mode, Mode::Fixed);
}

TEST(GestureFilterTime, AJumpIsALossNotADwell) {
  // 1 s jump with a fist on both sides: the candidate restarts after the jump
  // (a loss longer than the resume window), so one frame cannot engage.
  GestureFilter f(on(40.0));
  f.update(evidence_of(0, kFist));
  const GestureDecision& d = f.update(evidence_of(1000 * kMs, kFist));
  EXPECT_EQ(d.mode, Mode::Fixed);
  EXPECT_TRUE(d.reacquired);
  // A jump just under the gap (99 ms) counts 99 ms, but a dwell needs two frames: the second frame engages.
  GestureFilter g(on(40.0));
  EXPECT_EQ(g.update(evidence_of(0, kFist)).mode, Mode::Fixed);
  EXPECT_EQ(g.update(evidence_of(99 * kMs, kFist)).mode, Mode::Translation);
}

TEST(GestureFilterTime, AGapWithinTheResumeWindowResumes) {
  GestureFilter f(on(40.0));
  std::int64_t t = 0;
  for (int i = 0; i < 5; ++i, t += test::kFrameNs) f.update(evidence_of(t, kFist));
  const GestureDecision& d = f.update(evidence_of(t + 300 * kMs, kFist));  // no frames for 300 ms
  EXPECT_EQ(d.mode, Mode::Translation);
  EXPECT_TRUE(d.reacquired);
  EXPECT_TRUE(d.resumed);
}

TEST(GestureFilterParamsCheck, RejectsOutOfRange) {
  GestureFilterParams p = on();
  p.exit_probability = 0.9;  // above enter
  EXPECT_THROW(GestureFilter{p}, std::invalid_argument);
  p = on();
  p.enter_probability = 0.0;
  EXPECT_THROW(GestureFilter{p}, std::invalid_argument);
  p = on();
  p.dwell_ms = -1;
  EXPECT_THROW(GestureFilter{p}, std::invalid_argument);
  EXPECT_THROW(GestureFilter(on(), 0.0), std::invalid_argument);
  EXPECT_EQ(filter_state_name(FilterState::Gated), "gated");
}

// ---------------------------------------------------------------- in the pipe: tracking loss

using test::stick_hand;
using test::StickPose;


std::filesystem::path scratch(const std::string& name) { return test::output_dir(name); }

struct TrajectoryRow {
  std::int64_t t_ns;
  std::string mode;
  Eigen::Vector3d position;
};

std::vector<TrajectoryRow> read_trajectory(const std::filesystem::path& path) {
  std::ifstream in(path);
  std::vector<TrajectoryRow> rows;
  std::string line;
  std::getline(in, line);  // header
  while (std::getline(in, line)) {
    std::vector<std::string> cells;
    std::stringstream s(line);
    for (std::string cell; std::getline(s, cell, ',');) cells.push_back(cell);
    rows.push_back({std::stoll(cells[0]), cells[6], {std::stod(cells[7]), std::stod(cells[8]), std::stod(cells[9])}});
  }
  return rows;
}

// A fist moving +X at 0.1 m/s for 1 s, lost for 0.5 s while the hand moves
// 20 cm further (+0.4 m/s), then back, moving +X at 0.1 m/s for 1 s. The
// dropout is either inactive rows or no rows at all (a time gap).
std::vector<CaptureRow> dropout_session(bool rows_during_dropout) {
  std::vector<CaptureRow> rows;
  const int before = 72, lost = 36, after = 72;
  for (int i = 0; i < before + lost + after; ++i) {
    const std::int64_t t = i * test::kFrameNs;
    double x;
    if (i < before) {
      x = 0.1 * i / 72.0;
    } else if (i < before + lost) {
      x = 0.1 + 0.2 * (i - before) / static_cast<double>(lost);
    } else {
      x = 0.3 + 0.1 * (i - before - lost) / 72.0;
    }
    const bool dropped = i >= before && i < before + lost;
    if (dropped && !rows_during_dropout) continue;
    CaptureRow row;
    row.frame = stick_hand(StickPose::Fist, test::pose_at({0.1 + x, 1.1, -0.3}), t);
    if (dropped) {
      row.frame.active = false;
      for (auto& j : row.frame.joints) j.flags = 0;
    }
    row.label = "fist";
    Pose head;
    head.position = {0, 1.6, 0};
    row.head = head;
    rows.push_back(row);
  }
  return rows;
}

TEST(TrackingLoss, HalfSecondDropoutWhileTheHandMoved20cmDoesNotMoveTheView) {
  for (bool rows_during_dropout : {true, false}) {
    for (bool recommended : {true, false}) {
      SCOPED_TRACE(std::string(rows_during_dropout ? "inactive rows" : "no rows") + ", " +
                   (recommended ? "recommended config" : "bare pipe"));
      const auto dir = scratch(std::string("dropout_") + (rows_during_dropout ? "rows" : "gap") +
                               (recommended ? "_rec" : "_bare"));
      write_capture(dir / "dropout.capture.csv", {}, dropout_session(rows_during_dropout));
      ReplayOptions options;
      options.capture = dir / "dropout.capture.csv";
      options.out_dir = dir / "out";
      if (recommended) options.pipeline = test::hand_built_config();
      run_replay(test::hand_built_model(), options);
      const auto traj = read_trajectory(dir / "out" / "trajectory.csv");

      // No step of the view is larger than the hand's own steps outside the
      // dropout (0.1 m/s: 1.4 mm a frame; a little more for smoothing catch-up).
      double largest_step = 0.0;
      for (std::size_t i = 1; i < traj.size(); ++i) {
        largest_step = std::max(largest_step, (traj[i].position - traj[i - 1].position).norm());
      }
      EXPECT_LT(largest_step, 0.003);
      // Over the whole session the view moved by what the hand moved while
      // tracked (0.1 + 0.1 m, less the dwell and smoothing at the start),
      // never by the 20 cm the hand moved while lost.
      const double total = traj.back().position.x() - traj.front().position.x();
      EXPECT_GT(total, 0.17);
      EXPECT_LT(total, 0.2001);
      // And the motion resumed after the dropout (re-anchored, not stuck).
      EXPECT_EQ(traj.back().mode, "translation");
    }
  }
}

// ---------------------------------------------------------------- handedness

PipelineParams with_hand(HandChoice hand) {
  PipelineParams p;
  p.hand = hand;
  p.filter = on(0.0);
  p.handover_ms = 0.0;
  return p;
}

TEST(Handedness, OneHandIgnoresTheOther) {
  Pipeline pipe(test::hand_built_model(), "hand-built", with_hand(Hand::Left));
  for (int i = 0; i < 20; ++i) {
    const HandFrame left = stick_hand(StickPose::Flat, test::pose_at({-0.2, 1, -0.3}), i * test::kFrameNs, Hand::Left);
    const HandFrame right = stick_hand(StickPose::Fist, test::pose_at({0.2 + 0.01 * i, 1, -0.3}), i * test::kFrameNs, Hand::Right);
    const StepResult& r = pipe.step(&left, &right);
    ASSERT_EQ(r.mode, Mode::Fixed);
    ASSERT_EQ(r.hand, Hand::Left);
    ASSERT_FALSE(r.hands[1].classified);  // the right hand is not even classified
  }
  EXPECT_EQ(pipe.last().view.position, Eigen::Vector3d::Zero());
}

TEST(Handedness, EitherTheFirstToEngageHoldsAndTheOtherStaysFree) {
  Pipeline pipe(test::hand_built_model(), "hand-built", with_hand(HandChoice::either()));
  std::int64_t t = 0;
  const auto step = [&](StickPose l, double lx, StickPose r, double rx) {
    const HandFrame left = stick_hand(l, test::pose_at({lx, 1, -0.3}), t, Hand::Left);
    const HandFrame right = stick_hand(r, test::pose_at({rx, 1, -0.3}), t, Hand::Right);
    t += test::kFrameNs;
    return pipe.step(&left, &right);
  };
  // Nobody engaged: fixed, no holder.
  EXPECT_FALSE(step(StickPose::Flat, -0.2, StickPose::Flat, 0.2).holder.has_value());
  // The left makes a fist first: it holds and drives the view.
  EXPECT_EQ(step(StickPose::Fist, -0.2, StickPose::Flat, 0.2).holder, Hand::Left);
  for (int i = 1; i <= 10; ++i) {
    // Meanwhile the right hand makes fists and moves (the robot hand): ignored.
    const StepResult& r = step(StickPose::Fist, -0.2 + 0.01 * i, StickPose::Fist, 0.2 - 0.05 * i);
    ASSERT_EQ(r.holder, Hand::Left);
    ASSERT_EQ(r.hand, Hand::Left);
    ASSERT_EQ(r.mode, Mode::Translation);
  }
  EXPECT_NEAR(pipe.last().view.position.x(), 0.1, 1e-6);  // the left's 10 cm, not the right's -50 cm
  // The left lets go; the right is still in a fist: it does NOT take over (no onset).
  const StepResult& released = step(StickPose::Flat, -0.1, StickPose::Fist, -0.3);
  EXPECT_FALSE(released.holder.has_value());
  EXPECT_EQ(released.mode, Mode::Fixed);
  EXPECT_FALSE(step(StickPose::Flat, -0.1, StickPose::Fist, -0.31).holder.has_value());
  // The right opens and closes again: an onset, so it takes locomotion.
  step(StickPose::Flat, -0.1, StickPose::Flat, -0.31);
  EXPECT_EQ(step(StickPose::Flat, -0.1, StickPose::Fist, -0.31).holder, Hand::Right);
  step(StickPose::Flat, -0.1, StickPose::Fist, -0.26);
  EXPECT_NEAR(pipe.last().view.position.x(), 0.15, 1e-6);
}

TEST(Handedness, EitherHandoverWaitsForTheReleaseTime) {
  PipelineParams p = with_hand(HandChoice::either());
  p.handover_ms = 100.0;
  Pipeline pipe(test::hand_built_model(), "hand-built", p);
  std::int64_t t = 0;
  const auto step = [&](StickPose l, StickPose r) {
    const HandFrame left = stick_hand(l, test::pose_at({-0.2, 1, -0.3}), t, Hand::Left);
    const HandFrame right = stick_hand(r, test::pose_at({0.2, 1, -0.3}), t, Hand::Right);
    t += test::kFrameNs;
    return pipe.step(&left, &right);
  };
  step(StickPose::Fist, StickPose::Flat);
  ASSERT_EQ(pipe.last().holder, Hand::Left);
  // The left opens; within 100 ms the right's onset is refused, after it accepted.
  step(StickPose::Flat, StickPose::Flat);
  EXPECT_EQ(step(StickPose::Flat, StickPose::Fist).holder, Hand::Left);
  EXPECT_EQ(pipe.last().mode, Mode::Fixed);
  for (int i = 0; i < 8; ++i) step(StickPose::Flat, StickPose::Flat);  // > 100 ms fixed
  EXPECT_EQ(step(StickPose::Flat, StickPose::Fist).holder, Hand::Right);
}

TEST(Handedness, StepNeedsAFrame) {
  Pipeline pipe(test::hand_built_model(), "hand-built", with_hand(HandChoice::either()));
  EXPECT_THROW(pipe.step(nullptr, nullptr), std::invalid_argument);
  EXPECT_EQ(hand_choice_from_name("either"), HandChoice::either());
  EXPECT_EQ(hand_choice_from_name("left"), HandChoice(Hand::Left));
  EXPECT_FALSE(hand_choice_from_name("both").has_value());
  EXPECT_EQ(hand_choice_name(HandChoice::either()), "either");
}

TEST(Handedness, ReplayEitherPairsTheHandsRows) {
  // Left idle-flat with a fist stretch; right flat: --hand either follows the left's fist.
  const auto dir = scratch("either");
  std::vector<CaptureRow> rows;
  for (int i = 0; i < 144; ++i) {
    const std::int64_t t = i * test::kFrameNs;
    const bool fist = i >= 36 && i < 108;
    CaptureRow l;
    l.frame = stick_hand(fist ? StickPose::Fist : StickPose::Flat, test::pose_at({-0.2 + (fist ? 0.001 * (i - 36) : 0), 1, -0.3}),
                         t, Hand::Left);
    l.label = fist ? "fist" : "unknown";
    CaptureRow r;
    r.frame = stick_hand(StickPose::Flat, test::pose_at({0.2, 1, -0.3}), t, Hand::Right);
    r.label = "unknown";
    rows.push_back(l);
    rows.push_back(r);
  }
  write_capture(dir / "two.capture.csv", {}, rows);
  ReplayOptions options;
  options.capture = dir / "two.capture.csv";
  options.out_dir = dir / "out";
  options.hand = HandChoice::either();
  options.pipeline = with_hand(HandChoice::either());
  const nlohmann::json summary = run_replay(test::hand_built_model(), options);
  EXPECT_EQ(summary["frames"], 144);  // one step per frame pair
  EXPECT_EQ(summary["hand"], "either");
  EXPECT_EQ(summary["mode_switches"], 2);
  EXPECT_NEAR(summary["seconds_per_mode"]["translation"].get<double>(), 72 * test::kFrameNs * 1e-9, 1e-9);
  EXPECT_DOUBLE_EQ(summary["activation_latency_ms"]["median"].get<double>(), 0.0);  // zero dwell
  EXPECT_DOUBLE_EQ(summary["false_activations_per_min"].get<double>(), 0.0);
}


// ---------------------------------------------------------------- no allocation per frame

}  // namespace
}  // namespace handloco

namespace counting {
std::size_t allocations = 0;
}  // namespace counting

// Counts every allocation in this test binary; the test below looks at the
// count across its steps only. (GCC cannot see that this new and delete pair
// up through malloc/free, hence the pragma.)
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmismatched-new-delete"
void* operator new(std::size_t size) {
  ++counting::allocations;
  if (void* p = std::malloc(size == 0 ? 1 : size)) return p;
  throw std::bad_alloc();
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
#pragma GCC diagnostic pop

namespace handloco {
namespace {

TEST(PipelineAllocation, StepsDoNotAllocate) {
  for (HandChoice choice : {HandChoice(Hand::Right), HandChoice::either()}) {
    PipelineParams p = test::hand_built_config();
    p.hand = choice;
    Pipeline pipe(test::hand_built_model(), "hand-built", p);
    const Pose head{Eigen::Vector3d(0, 1.6, 0), Eigen::Quaterniond::Identity()};
    std::vector<HandFrame> frames;
    for (int i = 0; i < 400; ++i) {
      const StickPose pose = i % 100 < 40 ? StickPose::Fist : (i % 100 < 70 ? StickPose::Pointing : StickPose::Flat);
      Pose wrist = test::pose_at({0.1 + 0.002 * (i % 50), 1.1, -0.3});
      wrist.orientation = Eigen::AngleAxisd(0.01 * i, Eigen::Vector3d::UnitY());
      frames.push_back(stick_hand(pose, wrist, i * test::kFrameNs, Hand::Right));
      frames.push_back(stick_hand(StickPose::Flat, test::pose_at({-0.2, 1, -0.3}), i * test::kFrameNs, Hand::Left));
      if (i % 97 == 0) frames.back().active = false;
    }
    const std::size_t before = counting::allocations;
    for (std::size_t i = 0; i + 1 < frames.size(); i += 2) pipe.step(&frames[i + 1], &frames[i], &head);
    EXPECT_EQ(counting::allocations, before) << hand_choice_name(choice);
  }
}

}  // namespace
}  // namespace handloco
