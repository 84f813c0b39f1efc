// The interlock (pipe/interlock.hpp): finger flexion from positions, its
// verdict on the synthesizer's families, the veto on the probabilities, and the
// pipe that applies it before the gesture filter.

#include <gtest/gtest.h>

#include <cmath>
#include <numeric>

#include "handloco/io/capture_writer.hpp"
#include "handloco/pipe/config.hpp"
#include "handloco/pipe/interlock.hpp"
#include "handloco/pipe/pipeline.hpp"
#include "handloco/replay/filter_sweep.hpp"
#include "handloco/replay/gesture_metrics.hpp"
#include "handloco/synth/gestures.hpp"
#include "handloco/synth/kinematics.hpp"
#include "handloco/synth/random.hpp"
#include "handloco/synth/reference_hand.hpp"
#include "handloco/synth/skeleton.hpp"
#include "support/test_output.hpp"

namespace handloco {
namespace {

using synth::Family;

HandFrame hand_of(const synth::HandPose& pose, Hand hand = Hand::Right) {
  const Pose somewhere{Eigen::Vector3d(0.2, 1.1, -0.3),
                       Eigen::Quaterniond(Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 2, 3).normalized()))};
  return synth::place_hand(synth::pose_right_hand(synth::reference_skeleton(), pose), somewhere, hand, 0);
}

// The folded conditions, off in the shipped defaults, as the retrained candidate models need
// them (assets/models/README.md, "Retraining for Monado's hands").
InterlockParams folded_params() {
  InterlockParams p;
  p.pointing_others_min_flexion_deg = 85.0;
  p.pointing_others_min_knuckle_deg = 10.0;
  p.pointing_others_min_middle_joint_deg = 25.0;
  return p;
}

TEST(Interlock, AStraightFingerHasNoFlexionAndAFoldedOneAddsItsAngles) {
  HandFrame frame;
  frame.active = true;
  const auto put = [&](Joint j, Eigen::Vector3f p) {
    frame[j].position = p;
    frame[j].flags = location_flags::kPositionValid;
  };
  put(Joint::Wrist, {0, 0, 0});
  // Index straight along -z; the others bent 90 degrees at each of PIP and DIP.
  put(Joint::IndexProximal, {0, 0, -0.08f});
  put(Joint::IndexIntermediate, {0, 0, -0.12f});
  put(Joint::IndexDistal, {0, 0, -0.145f});
  put(Joint::IndexTip, {0, 0, -0.165f});
  for (Joint base : {Joint::MiddleProximal, Joint::RingProximal, Joint::LittleProximal}) {
    const auto j = [&](int k) { return static_cast<Joint>(index_of(base) + static_cast<std::size_t>(k)); };
    put(j(0), {0.02f, 0, -0.08f});
    put(j(1), {0.02f, 0, -0.12f});  // along -z
    put(j(2), {0.02f, -0.03f, -0.12f});  // down: 90 degrees
    put(j(3), {0.02f, -0.03f, -0.10f});  // back: another 90
  }
  const auto flexion = long_finger_flexion(frame);
  ASSERT_TRUE(flexion);
  EXPECT_NEAR(flexion->whole[0], 0.0f, 1e-3f);
  EXPECT_NEAR(flexion->middle_joint[0], 0.0f, 1e-3f);
  // Off the wrist's line by 2 cm over 8 cm at the knuckle, then 90 + 90 degrees.
  const float knuckle = static_cast<float>(std::atan2(0.02, 0.08) * 180.0 / 3.141592653589793);
  for (std::size_t f = 1; f < 4; ++f) {
    EXPECT_NEAR(flexion->whole[f], knuckle + 180.0f, 1e-3f);
    EXPECT_NEAR(flexion->middle_joint[f], 90.0f, 1e-3f);  // the first of the two right angles
    // The knuckle's flexion is measured across the knuckles' line: the sideways 14 degrees is none.
    EXPECT_NEAR(flexion->knuckle[f], 0.0f, 1e-3f);
  }
  const InterlockVerdict v = interlock_verdict(*flexion, InterlockParams{});
  EXPECT_FALSE(v.fist);  // the index is straight
  EXPECT_TRUE(v.pointing);  // the shipped defaults ask for the whole flexion alone
  // Curled at the middle and end joints with the knuckles straight: claws, not folded fingers.
  EXPECT_FALSE(interlock_verdict(*flexion, folded_params()).pointing);
  // Bent 30 degrees at the knuckle as well (toward the palm, -y): a point.
  for (Joint base : {Joint::MiddleProximal, Joint::RingProximal, Joint::LittleProximal}) {
    const auto j = [&](int k) { return static_cast<Joint>(index_of(base) + static_cast<std::size_t>(k)); };
    const Eigen::Vector3f knuckle_at = frame[j(0)].position;
    const Eigen::AngleAxisf fold(static_cast<float>(-30.0 * 3.141592653589793 / 180.0), Eigen::Vector3f::UnitX());
    for (int k = 1; k < 4; ++k) frame[j(k)].position = knuckle_at + fold * (frame[j(k)].position - knuckle_at);
  }
  const auto folded = long_finger_flexion(frame);
  ASSERT_TRUE(folded);
  for (std::size_t f = 1; f < 4; ++f) EXPECT_NEAR(folded->knuckle[f], 30.0f, 1e-3f);
  EXPECT_TRUE(interlock_verdict(*folded, folded_params()).pointing);

  frame[Joint::LittleDistal].flags = 0;
  EXPECT_FALSE(long_finger_flexion(frame));
  const InterlockVerdict unreadable = interlock_verdict(frame, InterlockParams{});
  EXPECT_FALSE(unreadable.fist);
  EXPECT_FALSE(unreadable.pointing);
  frame[Joint::LittleDistal].flags = location_flags::kPositionValid;
  frame[Joint::LittleDistal].position = frame[Joint::LittleIntermediate].position;  // coincident joints
  EXPECT_FALSE(long_finger_flexion(frame));
}

// The thresholds come from the synthesizer: every fist and pointing hand it
// labels passes, from all seven motion families (docs/interlock.md), the other families' motion is vetoed
// where their fingers say so, and either hand is checked the same way.
TEST(Interlock, EverySyntheticFistAndPointingHandPassesAndOpenFingersAreVetoed) {
  // The shipped defaults pass the six motion families of the default mix; pointing-uneven's
  // barely folded fingers (whole flexion 88 degrees and up) need the candidate's 85.
  for (const bool candidate : {false, true}) {
    SCOPED_TRACE(candidate ? "folded conditions" : "shipped defaults");
    const InterlockParams params = candidate ? folded_params() : InterlockParams{};
    synth::Rng rng(5);
    int fists = 0, pointing = 0;
    constexpr std::array<Family, 7> kMotions = {Family::Fist,          Family::FistLoose, Family::FistThumbUnder,
                                                Family::Pointing,      Family::PointingD, Family::PointingLoose,
                                                Family::PointingUneven};
    const std::size_t families = candidate ? kMotions.size() : kMotions.size() - 1;
    for (int i = 0; i < 6000; ++i) {
      const Family family = kMotions[static_cast<std::size_t>(i) % families];
      const synth::HandPose pose = synth::sample_pose(family, rng);
      if (synth::family_label(family, pose) == synth::kExcludedLabel) continue;
      const Hand hand = i % 12 < 6 ? Hand::Right : Hand::Left;
      const InterlockVerdict v = interlock_verdict(hand_of(pose, hand), params);
      if (synth::family_info(family).target == synth::GestureClass::Fist) {
        ++fists;
        EXPECT_TRUE(v.fist) << "fist draw " << i;
        EXPECT_FALSE(v.pointing) << "fist draw " << i;
      } else {
        ++pointing;
        const auto flexion = long_finger_flexion(hand_of(pose, hand));
        EXPECT_TRUE(v.pointing) << "pointing draw " << i << ", " << synth::family_info(family).name << ": whole "
                                << flexion->whole[0] << " " << flexion->whole[1] << " " << flexion->whole[2] << " "
                                << flexion->whole[3] << ", knuckles " << flexion->knuckle[1] << " "
                                << flexion->knuckle[2] << " " << flexion->knuckle[3] << ", middle joints "
                                << flexion->middle_joint[1] << " " << flexion->middle_joint[2] << " "
                                << flexion->middle_joint[3];
        EXPECT_FALSE(v.fist) << "pointing draw " << i;
      }
    }
    EXPECT_GT(fists, 2500);
    EXPECT_GT(pointing, 2500);
    // Neither motion for hands with more than the index straight.
    for (Family family : {Family::Open, Family::Flat, Family::V, Family::Three, Family::Four, Family::IndexPlus}) {
      const InterlockVerdict v = interlock_verdict(hand_of(synth::canonical_pose(family)), params);
      EXPECT_FALSE(v.fist) << synth::family_info(family).name;
      EXPECT_FALSE(v.pointing) << synth::family_info(family).name;
    }
    // A fist with the little finger out is no fist (the ASL letter I, or J).
    EXPECT_FALSE(interlock_verdict(hand_of(synth::canonical_pose(Family::LittleOut)), params).fist);
  }
}

// Fingers bent as far as a fist's but at the knuckles alone, the middle joints
// nearly straight, are no fist: what the real ASL J reads like through
// MediaPipe's depth (docs/interlock.md), and what a flat hand folded at the
// knuckles is. The whole flexion alone would let it through.
TEST(Interlock, FingersBentAtTheKnucklesAloneAreNoFist) {
  synth::HandPose knuckles = synth::canonical_pose(Family::Fist);
  for (synth::FingerAngles& f : knuckles.fingers) {
    f.mcp_flexion = 120.0f;
    f.pip_flexion = 40.0f;
    f.dip_flexion = 20.0f;
  }
  const auto flexion = long_finger_flexion(hand_of(knuckles));
  ASSERT_TRUE(flexion);
  for (std::size_t f = 0; f < 4; ++f) {
    EXPECT_GE(flexion->whole[f], InterlockParams{}.fist_min_flexion_deg) << "finger " << f;
    // Within a few degrees: the skeleton's bones do not lie exactly on its joint axes.
    EXPECT_NEAR(flexion->middle_joint[f], 40.0f, 5.0f) << "finger " << f;
  }
  EXPECT_FALSE(interlock_verdict(*flexion, InterlockParams{}).fist);
  InterlockParams whole_only;
  whole_only.fist_min_middle_joint_deg = 0.0;
  EXPECT_TRUE(interlock_verdict(*flexion, whole_only).fist);
  // The same fingers curled at the middle joint too: a fist.
  for (synth::FingerAngles& f : knuckles.fingers) f.pip_flexion = 75.0f;
  EXPECT_TRUE(interlock_verdict(hand_of(knuckles), InterlockParams{}).fist);
}

// Pointing's other fingers must be folded as the label rule's "folded" asks: bent at the
// knuckle and at the middle joint. A clawed finger (the knuckle straight) or one bent at the
// knuckle alone beside a pointing index is no point: the two kinds of hand the retrained pose
// model read as points in the synthesizer's sessions (docs/interlock.md, "Folded, not only
// flexed"). The whole flexion alone lets both through.
TEST(Interlock, APointsOtherFingersMustBeBentAtTheKnuckleAndAtTheMiddleJoint) {
  const InterlockParams folded = folded_params();
  const synth::HandPose point = synth::canonical_pose(Family::Pointing);
  ASSERT_TRUE(interlock_verdict(hand_of(point), folded).pointing);
  InterlockParams whole_only;  // the shipped defaults, at the candidate's whole flexion
  whole_only.pointing_others_min_flexion_deg = folded.pointing_others_min_flexion_deg;
  for (synth::Finger f : {synth::Finger::Middle, synth::Finger::Ring, synth::Finger::Little}) {
    synth::HandPose claw = point;
    claw.finger(f) = {2.0f, 0.0f, 85.0f, 57.0f};  // knuckle straight, middle and end joints bent
    const auto clawed = long_finger_flexion(hand_of(claw));
    ASSERT_TRUE(clawed);
    const std::size_t k = static_cast<std::size_t>(f) - 1;  // FingerFlexion counts from the index
    EXPECT_GE(clawed->whole[k], folded.pointing_others_min_flexion_deg);
    EXPECT_LT(clawed->knuckle[k], folded.pointing_others_min_knuckle_deg);
    EXPECT_FALSE(interlock_verdict(*clawed, folded).pointing) << "claw, finger " << k;

    synth::HandPose knuckle_only = point;
    knuckle_only.finger(f) = {95.0f, 0.0f, 12.0f, 8.0f};  // folded at the knuckle, the rest straight
    const auto bent = long_finger_flexion(hand_of(knuckle_only));
    ASSERT_TRUE(bent);
    EXPECT_GE(bent->whole[k], folded.pointing_others_min_flexion_deg);
    EXPECT_LT(bent->middle_joint[k], folded.pointing_others_min_middle_joint_deg);
    EXPECT_FALSE(interlock_verdict(*bent, folded).pointing) << "knuckle only, finger " << k;
    EXPECT_TRUE(interlock_verdict(*bent, whole_only).pointing) << "knuckle only, finger " << k;
  }
}

// A 2-D source's hand (MediaPipe 2-D: z = 0) has every joint in one plane: its flexion toward
// the camera is lost, so no knuckle or middle joint reads as bent. Pointing then asks for the
// whole flexion alone, as before the folded conditions; a hand in 3-D is never read as planar.
TEST(Interlock, AHandInOnePlaneIsAskedForTheWholeFlexionAlone) {
  HandFrame hand = hand_of(synth::canonical_pose(Family::Pointing));
  const auto solid = long_finger_flexion(hand);
  ASSERT_TRUE(solid);
  EXPECT_FALSE(solid->planar);
  // Flattened onto the plane through the wrist and the index and little knuckles.
  const Eigen::Vector3f wrist = hand[Joint::Wrist].position;
  const Eigen::Vector3f normal = (hand[Joint::IndexProximal].position - wrist)
                                     .cross(hand[Joint::LittleProximal].position - hand[Joint::IndexProximal].position)
                                     .normalized();
  for (JointPose& j : hand.joints) j.position -= normal * normal.dot(j.position - wrist);
  const auto flat = long_finger_flexion(hand);
  ASSERT_TRUE(flat);
  EXPECT_TRUE(flat->planar);
  InterlockParams whole_only;  // the shipped defaults, at the candidate's whole flexion
  whole_only.pointing_others_min_flexion_deg = folded_params().pointing_others_min_flexion_deg;
  EXPECT_EQ(interlock_verdict(*flat, folded_params()).pointing, interlock_verdict(*flat, whole_only).pointing);
  FingerFlexion as_if_solid = *flat;
  as_if_solid.planar = false;
  as_if_solid.knuckle = {0.0f, 0.0f, 0.0f, 0.0f};
  EXPECT_FALSE(interlock_verdict(as_if_solid, folded_params()).pointing);
}

TEST(Interlock, AVetoMovesTheMotionsProbabilityOntoUnknown) {
  std::array<float, 3> p{0.7f, 0.2f, 0.1f};
  apply_interlock({false, true}, 0, 1, 2, p);
  EXPECT_FLOAT_EQ(p[0], 0.0f);
  EXPECT_FLOAT_EQ(p[1], 0.2f);
  EXPECT_FLOAT_EQ(p[2], 0.8f);
  std::array<float, 3> q{0.3f, 0.7f, 0.0f};
  apply_interlock({false, false}, 0, 1, 2, q);
  EXPECT_FLOAT_EQ(q[2], 1.0f);
  std::array<float, 3> r{0.3f, 0.7f, 0.0f};
  apply_interlock({true, true}, 0, 1, 2, r);
  EXPECT_EQ(r, (std::array<float, 3>{0.3f, 0.7f, 0.0f}));
  // Rounding never lifts unknown above 1 (calibration rejects confidences above 1).
  std::array<float, 3> s{0.99999994f, 0.0f, 0.00000012f};
  apply_interlock({false, true}, 0, 1, 2, s);
  EXPECT_LE(s[2], 1.0f);
}

TEST(Interlock, ThresholdsOutsideACircleAreRefused) {
  InterlockParams p;
  p.fist_min_flexion_deg = -1.0;
  EXPECT_THROW(p.validate(), std::invalid_argument);
  p = {};
  p.fist_min_middle_joint_deg = 361.0;
  EXPECT_THROW(p.validate(), std::invalid_argument);
  p = {};
  p.pointing_others_min_flexion_deg = std::nan("");
  EXPECT_THROW(p.validate(), std::invalid_argument);
  p = {};
  p.pointing_others_min_knuckle_deg = -181.0;  // signed: -180 ... 180
  EXPECT_THROW(p.validate(), std::invalid_argument);
  p.pointing_others_min_knuckle_deg = -10.0;
  EXPECT_NO_THROW(p.validate());
  p = {};
  p.pointing_others_min_middle_joint_deg = 361.0;
  EXPECT_THROW(p.validate(), std::invalid_argument);
  p = {};
  p.dwell_ms = -1.0;
  EXPECT_THROW(p.validate(), std::invalid_argument);
  p.dwell_ms = std::nan("");
  EXPECT_THROW(p.validate(), std::invalid_argument);
  PipelineParams bad;
  bad.interlock.pointing_index_max_flexion_deg = 400.0;
  EXPECT_THROW(validate(bad), std::invalid_argument);
}

// A model that always answers fist with certainty: what reaches the filter is the interlock's call.
GestureModel always_fist() {
  DenseLayer layer;
  layer.weights = Eigen::MatrixXf::Zero(3, 168);
  layer.bias = Eigen::Vector3f(20.0f, 0.0f, 0.0f);
  layer.activation = Activation::Softmax;
  return GestureModel("paper168", Eigen::VectorXf::Zero(168), Eigen::VectorXf::Ones(168), {"fist", "pointing", "unknown"},
                      Mlp({layer}));
}

// The shipped defaults (interlock on) for the right hand.
PipelineParams right_hand_config() {
  PipelineParams params = default_config();
  params.hand = Hand::Right;
  return params;
}

TEST(Interlock, InThePipeAnOpenHandTheMlpCallsAFistStaysStill) {
  PipelineParams params = right_hand_config();
  Pipeline pipe(always_fist(), "always-fist", params);
  HandFrame open = hand_of(synth::canonical_pose(Family::Open));
  HandFrame fist = hand_of(synth::canonical_pose(Family::Fist));
  for (int i = 0; i < 30; ++i) {
    open.t_ns = i * 11'000'000LL;
    const StepResult& r = pipe.step(open);
    // The filter engages after its 30 ms dwell; from then on the interlock holds the onset back.
    EXPECT_EQ(r.interlocked, r.filter_state == FilterState::Engaged) << i;
    EXPECT_EQ(r.mode, Mode::Fixed);
    EXPECT_EQ(pipe.model().classes[static_cast<std::size_t>(r.gesture)], "fist");
    EXPECT_GT(r.probabilities[0], 0.99f);  // the MLP's own figures
  }
  EXPECT_TRUE(pipe.last().interlocked);
  // The fingers close: the onset the filter has held since is let through once
  // they have shown a fist for the interlock's dwell (20 ms: the third frame at
  // 11 ms), with no new dwell of the filter's.
  ASSERT_EQ(params.interlock.dwell_ms, 20.0);
  for (int i = 30; i < 32; ++i) {
    fist.t_ns = i * 11'000'000LL;
    EXPECT_EQ(pipe.step(fist).mode, Mode::Fixed) << i;
    EXPECT_TRUE(pipe.last().interlocked);
  }
  fist.t_ns = 32 * 11'000'000LL;
  EXPECT_EQ(pipe.step(fist).mode, Mode::Translation);
  EXPECT_FALSE(pipe.last().interlocked);
  // A motion under way is the filter's to end: an open frame inside the fist does not stop it.
  open.t_ns = 33 * 11'000'000LL;
  EXPECT_EQ(pipe.step(open).mode, Mode::Translation);
  Mode mode = Mode::Fixed;
  for (int i = 34; i < 60; ++i) {
    fist.t_ns = i * 11'000'000LL;
    const StepResult& r = pipe.step(fist);
    EXPECT_FALSE(r.interlocked);
    mode = r.mode;
  }
  EXPECT_EQ(mode, Mode::Translation);  // the same model, a hand the fingers agree is a fist

  params.interlock.enabled = false;
  Pipeline bare(always_fist(), "always-fist", params);
  for (int i = 0; i < 30; ++i) {
    open.t_ns = i * 11'000'000LL;
    mode = bare.step(open).mode;
  }
  EXPECT_EQ(mode, Mode::Translation);  // without the interlock the MLP alone decides
}

TEST(Interlock, AMotionTheFilterResumesAfterATrackingGapIsNoNewOnset) {
  // A fist under way, a frame without a usable hand (tracking lost), then the
  // hand back with loose fingers: the filter resumes its fist, and the
  // interlock, which checks onsets only, lets the motion go on (it held one
  // frame here before: the resumption looked like an onset).
  PipelineParams params = right_hand_config();
  Pipeline pipe(always_fist(), "always-fist", params);
  HandFrame fist = hand_of(synth::canonical_pose(Family::Fist));
  HandFrame open = hand_of(synth::canonical_pose(Family::Open));
  std::int64_t t = 0;
  for (int i = 0; i < 20; ++i, t += 11'000'000LL) {
    fist.t_ns = t;
    pipe.step(fist);
  }
  ASSERT_EQ(pipe.last().mode, Mode::Translation);
  HandFrame lost = fist;
  lost.active = false;
  lost.t_ns = t;
  t += 11'000'000LL;
  EXPECT_EQ(pipe.step(lost).filter_state, FilterState::Gated);
  EXPECT_EQ(pipe.last().mode, Mode::Fixed);
  open.t_ns = t;
  EXPECT_EQ(pipe.step(open).mode, Mode::Translation);
  EXPECT_FALSE(pipe.last().interlocked);

  // An onset the interlock held stays held across the gap: open fingers, a
  // gap, open fingers, while the MLP says fist throughout.
  Pipeline held(always_fist(), "always-fist", params);
  t = 0;
  for (int i = 0; i < 20; ++i, t += 11'000'000LL) {
    open.t_ns = t;
    held.step(open);
  }
  ASSERT_TRUE(held.last().interlocked);
  lost.t_ns = t;
  t += 11'000'000LL;
  held.step(lost);
  open.t_ns = t;
  EXPECT_EQ(held.step(open).mode, Mode::Fixed);
  EXPECT_TRUE(held.last().interlocked);
}

constexpr std::int64_t kFrame = 13'888'889;  // 72 Hz

TEST(Interlock, TheSteadyVerdictAllowsAMotionOnceTheFingersHaveShownItForTheDwell) {
  const InterlockVerdict fist_only{true, false}, neither{false, false};
  SteadyVerdict steady(/*dwell_ms=*/20.0, /*max_frame_gap_ms=*/100.0);
  std::int64_t t = 0;
  const auto next = [&](bool usable, const InterlockVerdict& v, std::int64_t dt = kFrame) {
    const InterlockVerdict out = steady.update(t, usable, v);
    t += dt;
    return out;
  };
  // Timed as the filter's dwell: the first frame counts 0 ms, the second 13.9, the third 27.8 >= 20.
  EXPECT_FALSE(next(true, fist_only).fist);
  EXPECT_FALSE(next(true, fist_only).fist);
  const InterlockVerdict third = next(true, fist_only);
  EXPECT_TRUE(third.fist);
  EXPECT_FALSE(third.pointing);
  EXPECT_TRUE(next(true, fist_only).fist);
  // One frame without the fist starts its run again: two more are not enough.
  EXPECT_FALSE(next(true, neither).fist);
  EXPECT_FALSE(next(true, fist_only).fist);
  EXPECT_FALSE(next(true, fist_only).fist);
  EXPECT_TRUE(next(true, fist_only).fist);
  // A gated frame (no usable hand) allows nothing and ends the run, whatever its verdict says.
  EXPECT_FALSE(next(false, fist_only).fist);
  EXPECT_FALSE(next(true, fist_only).fist);
  EXPECT_FALSE(next(true, fist_only, /*dt=*/150'000'000).fist);
  // A gap longer than max_frame_gap_ms (150 ms above) is a loss too: the run restarts after it.
  EXPECT_FALSE(next(true, fist_only).fist);
  EXPECT_FALSE(next(true, fist_only).fist);
  EXPECT_TRUE(next(true, fist_only).fist);
  // A repeated timestamp adds no time: two frames at the same instant after one are still under 20 ms.
  SteadyVerdict repeated(20.0, 100.0);
  EXPECT_FALSE(repeated.update(0, true, fist_only).fist);
  EXPECT_FALSE(repeated.update(15'000'000, true, fist_only).fist);
  EXPECT_FALSE(repeated.update(15'000'000, true, fist_only).fist);
  EXPECT_TRUE(repeated.update(20'000'000, true, fist_only).fist);
  // Dwell 0: the frame alone, as before the dwell existed.
  SteadyVerdict single(0.0, 100.0);
  EXPECT_TRUE(single.update(0, true, fist_only).fist);
  EXPECT_FALSE(single.update(kFrame, true, neither).fist);
  EXPECT_TRUE(single.update(2 * kFrame, true, fist_only).fist);
  // A positive dwell needs two frames, however long the first interval was.
  SteadyVerdict two(1.0, 100.0);
  EXPECT_FALSE(two.update(0, true, fist_only).fist);
  EXPECT_TRUE(two.update(kFrame, true, fist_only).fist);
}

// The false activation the dwell is for (docs/interlock.md): a hand at the
// boundary whose finger states flick into the motion for a frame or two at a
// time (tracker noise on a half-folded finger), while the MLP is sure of it.
TEST(Interlock, FingersThatShowAMotionForLessThanTheDwellStartNothing) {
  const HandFrame open = hand_of(synth::canonical_pose(Family::Open));
  const HandFrame fist = hand_of(synth::canonical_pose(Family::Fist));
  // Two fist frames in every five, at 72 Hz, for two seconds.
  const auto run = [&](const PipelineParams& params) {
    Pipeline pipe(always_fist(), "always-fist", params);
    int moving = 0;
    for (int i = 0; i < 144; ++i) {
      HandFrame frame = i % 5 >= 3 ? fist : open;
      frame.t_ns = i * kFrame;
      if (pipe.step(frame).mode != Mode::Fixed) ++moving;
    }
    return moving;
  };
  PipelineParams params = right_hand_config();
  EXPECT_EQ(run(params), 0);
  params.interlock.dwell_ms = 0.0;  // the frame alone: the first fist frame after the filter's dwell starts it
  EXPECT_GT(run(params), 100);
}

TEST(Interlock, HoldOnsetHoldsARefusedOnsetAndNothingElse) {
  const InterlockVerdict pointing_only{false, true};
  EXPECT_EQ(hold_onset(Mode::Translation, Mode::Fixed, pointing_only), Mode::Fixed);        // refused onset
  EXPECT_EQ(hold_onset(Mode::Rotation, Mode::Fixed, pointing_only), Mode::Rotation);        // allowed onset
  EXPECT_EQ(hold_onset(Mode::Translation, Mode::Translation, pointing_only), Mode::Translation);  // under way
  EXPECT_EQ(hold_onset(Mode::Translation, Mode::Rotation, pointing_only), Mode::Fixed);     // a switch is an onset
  EXPECT_EQ(hold_onset(Mode::Fixed, Mode::Translation, pointing_only), Mode::Fixed);
  EXPECT_EQ(hold_onset(Mode::Translation, Mode::Fixed, InterlockVerdict{}), Mode::Translation);
}

// tune-filter measures the settings as the pipe runs them: an MLP that calls
// every hand a fist, on open hands (unknown) around a real fist, activates
// only in the fist with the interlock, both in the pipe and in the sweep.
TEST(Interlock, TheFilterSweepHoldsTheOnsetsThePipeHolds) {
  const HandFrame open = hand_of(synth::canonical_pose(Family::Open));
  const HandFrame fist = hand_of(synth::canonical_pose(Family::Fist));
  std::vector<CaptureRow> rows;
  for (int i = 0; i < 180; ++i) {
    const bool closed = i >= 60 && i < 120;
    CaptureRow row;
    row.frame = closed ? fist : open;
    row.frame.t_ns = i * 11'000'000LL;
    row.label = closed ? "fist" : "unknown";
    rows.push_back(row);
  }
  const auto capture = test::output_dir() / "open-fist-open.capture.csv";
  write_capture(capture, {}, rows);

  PipelineParams params = right_hand_config();
  // The pipe's own mode stream, scored as replay scores it.
  const auto pipe_metrics = [&](const PipelineParams& p) {
    Pipeline pipe(always_fist(), "always-fist", p);
    GestureMetrics metrics;
    for (const CaptureRow& row : rows) {
      const StepResult& r = pipe.step(row.frame);
      metrics.add(row.frame.t_ns, *label_kind_from_name(row.label), r.mode);
    }
    metrics.end_session(rows.back().frame.t_ns);
    return metrics.summary();
  };
  const GestureMetricsSummary pipe_with = pipe_metrics(params);
  const auto sessions = classify_captures({capture}, always_fist(), Hand::Right, false, {}, params.interlock);
  const GestureMetricsSummary sweep_with = measure_filter(sessions, params.filter, params.timing.max_frame_gap_ms);
  EXPECT_EQ(sweep_with.false_activations, 0u);
  EXPECT_EQ(sweep_with.missed_activations, 0u);
  EXPECT_EQ(sweep_with.false_activations, pipe_with.false_activations);
  EXPECT_EQ(sweep_with.latency_median_ms, pipe_with.latency_median_ms);

  // Without it the open hands activate, in both.
  const GestureMetricsSummary sweep_without =
      measure_filter(sessions, params.filter, params.timing.max_frame_gap_ms, /*apply_interlock=*/false);
  EXPECT_GE(sweep_without.false_activations, 1u);
  params.interlock.enabled = false;
  EXPECT_EQ(pipe_metrics(params).false_activations, sweep_without.false_activations);
  const auto unchecked = classify_captures({capture}, always_fist(), Hand::Right, false, {}, params.interlock);
  EXPECT_EQ(measure_filter(unchecked, params.filter, params.timing.max_frame_gap_ms).false_activations,
            sweep_without.false_activations);
}

}  // namespace
}  // namespace handloco
