// Joint layouts: the Oculus-24, WebXR-25 and MediaPipe-21 tables and conversions.

#include "handloco/io/capture_reader.hpp"
#include "handloco/hand/layouts.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <bitset>
#include <cmath>
#include <fstream>
#include <limits>
#include <numbers>
#include <set>
#include <sstream>
#include <string>
#include <string_view>
#include <vector>

#include "core/shared_data.hpp"

namespace handloco {
namespace {

using Eigen::Quaternionf;
using Eigen::Vector3f;

using test::kQuestPoses;
constexpr const char* kQuestWebXr = "data/hands/quest_handywork/handywork_poses_joints.csv";

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> cells;
  std::stringstream ss(line);
  std::string cell;
  while (std::getline(ss, cell, ',')) cells.push_back(cell);
  if (!line.empty() && line.back() == ',') cells.emplace_back();
  return cells;
}

// The frames of a capture file, through the project's reader.
std::vector<HandFrame> capture_frames(const std::filesystem::path& path) {
  std::vector<HandFrame> frames;
  for (const CaptureRow& row : read_capture(path)) frames.push_back(row.frame);
  return frames;
}

// A frame whose every joint is distinguishable: position, orientation, radius
// and flags all depend on the joint index.
HandFrame numbered_frame() {
  HandFrame f;
  f.t_ns = 42;
  f.hand = Hand::Left;
  f.active = true;
  for (std::size_t j = 0; j < kJointCount; ++j) {
    const float k = static_cast<float>(j);
    f.joints[j].position = Vector3f(0.01f * k, -0.02f * k, 0.5f + 0.03f * k);
    f.joints[j].orientation = Quaternionf(Eigen::AngleAxisf(0.1f * k, Vector3f(1.0f, k, 2.0f).normalized()));
    f.joints[j].radius = 0.001f * k;
    f.joints[j].flags = static_cast<std::uint32_t>(j % 16);
  }
  return f;
}

// ------------------------------------------------------------------ Oculus

TEST(Oculus24, NamesAreOvrSkeletonOrder) {
  const std::vector<std::string> expected = {
      "WristRoot", "ForearmStub", "Thumb0",  "Thumb1",  "Thumb2",   "Thumb3",  "Index1",   "Index2",
      "Index3",    "Middle1",     "Middle2", "Middle3", "Ring1",    "Ring2",   "Ring3",    "Pinky0",
      "Pinky1",    "Pinky2",      "Pinky3",  "ThumbTip", "IndexTip", "MiddleTip", "RingTip", "PinkyTip"};
  ASSERT_EQ(kOculusBoneCount, expected.size());
  for (std::size_t b = 0; b < kOculusBoneCount; ++b) EXPECT_EQ(kOculusBoneNames[b], expected[b]) << b;
  // OVRPlugin.BoneId numbers.
  EXPECT_EQ(index_of(OculusBone::Thumb0), 2u);
  EXPECT_EQ(index_of(OculusBone::Pinky0), 15u);
  EXPECT_EQ(index_of(OculusBone::ThumbTip), 19u);
  EXPECT_EQ(index_of(OculusBone::PinkyTip), 23u);
  EXPECT_EQ(oculus_bone_name(OculusBone::Middle2), "Middle2");
}

TEST(Oculus24, MappingPicksTheRightJoints) {
  // Written out by name so that a shifted row in the table cannot pass.
  const std::vector<std::pair<std::string, std::string>> expected = {
      {"WristRoot", "wrist"},
      {"ForearmStub", ""},
      {"Thumb0", ""},
      {"Thumb1", "thumb_metacarpal"},
      {"Thumb2", "thumb_proximal"},
      {"Thumb3", "thumb_distal"},
      {"Index1", "index_proximal"},
      {"Index2", "index_intermediate"},
      {"Index3", "index_distal"},
      {"Middle1", "middle_proximal"},
      {"Middle2", "middle_intermediate"},
      {"Middle3", "middle_distal"},
      {"Ring1", "ring_proximal"},
      {"Ring2", "ring_intermediate"},
      {"Ring3", "ring_distal"},
      {"Pinky0", "little_metacarpal"},
      {"Pinky1", "little_proximal"},
      {"Pinky2", "little_intermediate"},
      {"Pinky3", "little_distal"},
      {"ThumbTip", "thumb_tip"},
      {"IndexTip", "index_tip"},
      {"MiddleTip", "middle_tip"},
      {"RingTip", "ring_tip"},
      {"PinkyTip", "little_tip"},
  };
  ASSERT_EQ(expected.size(), kOculusBoneCount);
  for (std::size_t b = 0; b < kOculusBoneCount; ++b) {
    EXPECT_EQ(kOculusBoneNames[b], expected[b].first);
    const auto j = oculus_source_joint(static_cast<OculusBone>(b));
    if (expected[b].second.empty()) {
      EXPECT_FALSE(j.has_value()) << expected[b].first;
    } else {
      ASSERT_TRUE(j.has_value()) << expected[b].first;
      EXPECT_EQ(joint_name(*j), expected[b].second) << expected[b].first;
    }
  }
}

TEST(Oculus24, EveryJointUsedAtMostOnceAndMaskMatches) {
  std::set<Joint> used;
  for (const auto& j : kOculusBoneJoint) {
    if (j) {
      EXPECT_TRUE(used.insert(*j).second) << joint_name(*j) << " used twice";
    }
  }
  EXPECT_EQ(used.size(), 22u);
  const std::bitset<32> mask(oculus24_joint_mask());
  EXPECT_EQ(mask.count(), 22u);
  for (std::size_t j = 0; j < kJointCount; ++j) {
    EXPECT_EQ(mask.test(j), used.count(static_cast<Joint>(j)) == 1) << kJointNames[j];
  }
  for (Joint unused : {Joint::Palm, Joint::IndexMetacarpal, Joint::MiddleMetacarpal, Joint::RingMetacarpal}) {
    EXPECT_FALSE(mask.test(index_of(unused))) << joint_name(unused);
  }
}

TEST(Oculus24, MappedBonesAreCopiedExactly) {
  const HandFrame f = numbered_frame();
  std::array<JointPose, kOculusBoneCount> out;
  to_oculus24(f, out);
  for (std::size_t b = 0; b < kOculusBoneCount; ++b) {
    const auto j = kOculusBoneJoint[b];
    if (!j) continue;
    const JointPose& src = f[*j];
    EXPECT_EQ(out[b].position, src.position) << kOculusBoneNames[b];
    EXPECT_EQ(out[b].orientation.coeffs(), src.orientation.coeffs()) << kOculusBoneNames[b];
    EXPECT_EQ(out[b].radius, src.radius) << kOculusBoneNames[b];
    EXPECT_EQ(out[b].flags, src.flags) << kOculusBoneNames[b];
  }
}

TEST(Oculus24, ForearmStubSitsBehindTheWristAlongItsZ) {
  HandFrame f = numbered_frame();
  JointPose& wrist = f[Joint::Wrist];
  wrist.position = {1.0f, 2.0f, 3.0f};
  // Wrist rotated 90 degrees about Y: its +Z axis points along world +X.
  wrist.orientation = Quaternionf(Eigen::AngleAxisf(std::numbers::pi_v<float> / 2, Vector3f::UnitY()));
  wrist.flags = location_flags::kPositionValid | location_flags::kOrientationValid;
  std::array<JointPose, kOculusBoneCount> out;
  to_oculus24(f, out);
  const JointPose& stub = out[index_of(OculusBone::ForearmStub)];
  EXPECT_TRUE(stub.position.isApprox(Vector3f(1.0f + kForearmStubOffset, 2.0f, 3.0f), 1e-6f)) << stub.position.transpose();
  EXPECT_TRUE(stub.orientation.isApprox(wrist.orientation));
  EXPECT_EQ(stub.flags, wrist.flags);
  EXPECT_TRUE(std::isnan(stub.radius));
  EXPECT_GT(kForearmStubOffset, 0.0f);
}

TEST(Oculus24, Thumb0LiesOnTheWristMetacarpalSegmentAndPointsAlongIt) {
  HandFrame f = numbered_frame();
  JointPose& wrist = f[Joint::Wrist];
  JointPose& meta = f[Joint::ThumbMetacarpal];
  wrist.position = {0.1f, 1.2f, -0.3f};
  meta.position = wrist.position + Vector3f(-0.02f, -0.025f, -0.038f);
  meta.orientation = Quaternionf(0.727f, 0.058f, 0.323f, 0.603f).normalized();
  wrist.flags = location_flags::kAll;
  meta.flags = location_flags::kPositionValid | location_flags::kOrientationValid;
  std::array<JointPose, kOculusBoneCount> out;
  to_oculus24(f, out);
  const JointPose& t0 = out[index_of(OculusBone::Thumb0)];

  EXPECT_TRUE(t0.position.isApprox(wrist.position + kThumb0Fraction * (meta.position - wrist.position), 1e-6f));
  EXPECT_EQ(t0.flags, wrist.flags & meta.flags);
  EXPECT_TRUE(std::isnan(t0.radius));
  // +Z from the bone's far end toward the wrist.
  const Vector3f along = (wrist.position - meta.position).normalized();
  EXPECT_GT((t0.orientation * Vector3f::UnitZ()).dot(along), 1.0f - 1e-5f);
  // Pure swing from the metacarpal: the turn from the metacarpal's frame to
  // Thumb0's has its axis perpendicular to both Z axes, so no roll is added.
  const Vector3f zm = meta.orientation * Vector3f::UnitZ();
  const Eigen::AngleAxisf turn(t0.orientation * meta.orientation.conjugate());
  EXPECT_GT(turn.angle(), 0.05f);  // the example is not trivial
  EXPECT_NEAR(turn.axis().dot(zm), 0.0f, 1e-4f);
  EXPECT_NEAR(turn.axis().dot(along), 0.0f, 1e-4f);
}

TEST(Oculus24, DerivedBonesFollowRigidMotions) {
  HandFrame f = numbered_frame();
  f[Joint::ThumbMetacarpal].position = f[Joint::Wrist].position + Vector3f(-0.02f, -0.03f, -0.04f);
  std::array<JointPose, kOculusBoneCount> a;
  to_oculus24(f, a);
  const Quaternionf r(Eigen::AngleAxisf(2.0f, Vector3f(0.3f, -1.0f, 0.5f).normalized()));
  const Vector3f t(0.4f, -1.5f, 2.0f);
  for (auto& j : f.joints) {
    j.position = r * j.position + t;
    j.orientation = r * j.orientation;
  }
  std::array<JointPose, kOculusBoneCount> b;
  to_oculus24(f, b);
  for (OculusBone bone : {OculusBone::ForearmStub, OculusBone::Thumb0}) {
    const std::size_t i = index_of(bone);
    EXPECT_TRUE(b[i].position.isApprox(r * a[i].position + t, 1e-5f)) << oculus_bone_name(bone);
    EXPECT_GT(std::abs(b[i].orientation.dot(r * a[i].orientation)), 1.0f - 1e-5f) << oculus_bone_name(bone);
  }
}

TEST(Oculus24, Thumb0DegenerateCasesAreDeterministic) {
  HandFrame f = numbered_frame();
  JointPose& meta = f[Joint::ThumbMetacarpal];
  // Coincident with the wrist: no segment, the metacarpal's orientation.
  meta.position = f[Joint::Wrist].position;
  std::array<JointPose, kOculusBoneCount> out;
  to_oculus24(f, out);
  EXPECT_TRUE(out[index_of(OculusBone::Thumb0)].orientation.isApprox(meta.orientation));
  // Metacarpal +Z pointing straight away from the wrist: a half turn about its X.
  meta.orientation = Quaternionf::Identity();
  meta.position = f[Joint::Wrist].position + Vector3f(0.0f, 0.0f, 0.04f);
  to_oculus24(f, out);
  const Quaternionf& q0 = out[index_of(OculusBone::Thumb0)].orientation;
  EXPECT_TRUE(std::isfinite(q0.w()));
  EXPECT_GT(std::abs(q0.dot(Quaternionf(0.0f, 1.0f, 0.0f, 0.0f))), 1.0f - 1e-6f);
  EXPECT_GT((q0 * Vector3f::UnitZ()).dot(Vector3f(0.0f, 0.0f, -1.0f)), 1.0f - 1e-6f);
}

TEST(Oculus24, RealQuestThumb0IsCloseToTheMetacarpal) {
  HANDLOCO_REQUIRE_SHARED(kQuestPoses);
  const auto frames = capture_frames(handloco::test::shared_path(kQuestPoses));
  ASSERT_EQ(frames.size(), 14u);
  for (const HandFrame& f : frames) {
    std::array<JointPose, kOculusBoneCount> out;
    to_oculus24(f, out);
    const JointPose& t0 = out[index_of(OculusBone::Thumb0)];
    const JointPose& t1 = out[index_of(OculusBone::Thumb1)];
    EXPECT_EQ(t0.flags, location_flags::kAll);
    // The wrist -> CMC line and the metacarpal run within 30 degrees of each
    // other on real hands (measured 5..26), so Thumb0 is a mild swing.
    EXPECT_LT(t0.orientation.angularDistance(t1.orientation), 30.0f * std::numbers::pi_v<float> / 180.0f) << f.t_ns;
    // Half way between the wrist (the origin: `space: wrist`) and the CMC.
    EXPECT_NEAR(t0.position.norm(), 0.5f * t1.position.norm(), 1e-6f);
  }
}

// ------------------------------------------------------------------- WebXR

TEST(WebXr25, IsOpenXrWithoutThePalm) {
  std::set<Joint> used;
  for (std::size_t i = 0; i < kWebXrJointCount; ++i) {
    EXPECT_EQ(index_of(kWebXrJoint[i]), i + 1);
    EXPECT_TRUE(used.insert(kWebXrJoint[i]).second);
    EXPECT_EQ(webxr25_index(kWebXrJoint[i]), i);
  }
  EXPECT_EQ(used.count(Joint::Palm), 0u);
  EXPECT_FALSE(webxr25_index(Joint::Palm).has_value());
  EXPECT_EQ(kWebXrJoint.front(), Joint::Wrist);
  EXPECT_EQ(kWebXrJoint.back(), Joint::LittleTip);
}

TEST(WebXr25, RoundTripLeavesThePalmInvalid) {
  const HandFrame f = numbered_frame();
  std::array<JointPose, kWebXrJointCount> w;
  to_webxr25(f, w);
  EXPECT_EQ(w[0].position, f[Joint::Wrist].position);
  const HandFrame back = from_webxr25(w, Hand::Right, 7);
  EXPECT_TRUE(back.active);
  EXPECT_EQ(back.hand, Hand::Right);
  EXPECT_EQ(back.t_ns, 7);
  EXPECT_EQ(back[Joint::Palm].flags, 0u);
  EXPECT_FALSE(back[Joint::Palm].position_valid());
  for (std::size_t j = 1; j < kJointCount; ++j) {
    EXPECT_EQ(back.joints[j].position, f.joints[j].position) << kJointNames[j];
    EXPECT_EQ(back.joints[j].orientation.coeffs(), f.joints[j].orientation.coeffs()) << kJointNames[j];
    EXPECT_EQ(back.joints[j].flags, f.joints[j].flags) << kJointNames[j];
  }
}

// The original WebXR dump names both indices and the WebXR joint name on every
// row: our table must agree, and from_webxr25 must give the capture file's frames.
TEST(WebXr25, MatchesTheRealQuestDump) {
  HANDLOCO_REQUIRE_SHARED(kQuestWebXr);
  HANDLOCO_REQUIRE_SHARED(kQuestPoses);
  std::ifstream in(handloco::test::shared_path(kQuestWebXr));
  std::string line;
  std::getline(in, line);  // header
  std::vector<std::array<JointPose, kWebXrJointCount>> hands;
  std::size_t rows = 0;
  while (std::getline(in, line)) {
    if (line.empty()) continue;
    const auto c = split(line);  // pose,hand,webxr_joint_index,openxr_joint_index,joint,px..qw
    ASSERT_EQ(c.size(), 12u) << line;
    const std::size_t w = std::stoul(c[2]);
    ASSERT_LT(w, kWebXrJointCount);
    EXPECT_EQ(index_of(kWebXrJoint[w]), std::stoul(c[3])) << line;
    // WebXR names -> ours: "index-finger-phalanx-proximal" -> "index_proximal".
    std::string name = c[4];
    for (const std::string_view drop : {"-finger", "phalanx-"}) {
      for (auto at = name.find(drop); at != std::string::npos; at = name.find(drop)) name.erase(at, drop.size());
    }
    if (name.rfind("pinky", 0) == 0) name.replace(0, 5, "little");
    for (char& ch : name) ch = ch == '-' ? '_' : ch;
    EXPECT_EQ(joint_name(kWebXrJoint[w]), name) << line;
    if (w == 0) hands.emplace_back();
    JointPose& p = hands.back()[w];
    p.position = {std::stof(c[5]), std::stof(c[6]), std::stof(c[7])};
    p.orientation = Quaternionf(std::stof(c[11]), std::stof(c[8]), std::stof(c[9]), std::stof(c[10]));
    p.flags = location_flags::kAll;
    ++rows;
  }
  EXPECT_EQ(rows, 14u * kWebXrJointCount);
  const auto frames = capture_frames(handloco::test::shared_path(kQuestPoses));
  ASSERT_EQ(hands.size(), frames.size());
  for (std::size_t h = 0; h < hands.size(); ++h) {
    const HandFrame f = from_webxr25(hands[h], frames[h].hand, frames[h].t_ns);
    EXPECT_EQ(f[Joint::Palm].flags, frames[h][Joint::Palm].flags);  // both: no palm
    for (std::size_t j = 1; j < kJointCount; ++j) {
      EXPECT_LT((f.joints[j].position - frames[h].joints[j].position).cwiseAbs().maxCoeff(), 1e-6f)
          << h << " " << kJointNames[j];
      EXPECT_GT(std::abs(f.joints[j].orientation.dot(frames[h].joints[j].orientation)), 1.0f - 1e-5f)
          << h << " " << kJointNames[j];
    }
  }
}

// --------------------------------------------------------------- MediaPipe

TEST(MediaPipe21, TableMatchesTheSharedReadme) {
  // ../shared/README.md: 0 wrist; thumb 1 CMC, 2 MCP, 3 IP, 4 tip; index 5 MCP,
  // 6 PIP, 7 DIP, 8 tip; middle 9-12; ring 13-16; little 17-20. Onto OpenXR:
  // thumb 1..4 -> thumb_metacarpal..thumb_tip; finger MCP, PIP, DIP, tip ->
  // _proximal, _intermediate, _distal, _tip.
  const std::vector<std::string> expected = {
      "wrist",
      "thumb_metacarpal", "thumb_proximal",      "thumb_distal",  "thumb_tip",
      "index_proximal",   "index_intermediate",  "index_distal",  "index_tip",
      "middle_proximal",  "middle_intermediate", "middle_distal", "middle_tip",
      "ring_proximal",    "ring_intermediate",   "ring_distal",   "ring_tip",
      "little_proximal",  "little_intermediate", "little_distal", "little_tip"};
  ASSERT_EQ(expected.size(), kMediaPipeLandmarkCount);
  std::set<Joint> used;
  for (std::size_t i = 0; i < kMediaPipeLandmarkCount; ++i) {
    EXPECT_EQ(joint_name(kMediaPipeJoint[i]), expected[i]) << "landmark " << i;
    EXPECT_TRUE(used.insert(kMediaPipeJoint[i]).second) << "landmark " << i;
    EXPECT_EQ(mediapipe21_index(kMediaPipeJoint[i]), i);
  }
  for (Joint absent : {Joint::Palm, Joint::IndexMetacarpal, Joint::MiddleMetacarpal, Joint::RingMetacarpal,
                       Joint::LittleMetacarpal}) {
    EXPECT_FALSE(mediapipe21_index(absent).has_value()) << joint_name(absent);
  }
}

TEST(MediaPipe21, FrameHasPositionsOnlyOnMappedJoints) {
  std::array<Vector3f, kMediaPipeLandmarkCount> lm;
  for (std::size_t i = 0; i < lm.size(); ++i) lm[i] = Vector3f(0.1f * static_cast<float>(i), 1.0f, -2.0f);
  const HandFrame f = from_mediapipe21(lm, Hand::Left, 123);
  EXPECT_TRUE(f.active);
  EXPECT_EQ(f.hand, Hand::Left);
  EXPECT_EQ(f.t_ns, 123);
  for (std::size_t j = 0; j < kJointCount; ++j) {
    const Joint joint = static_cast<Joint>(j);
    const JointPose& p = f[joint];
    EXPECT_FALSE(p.orientation_valid()) << kJointNames[j];
    EXPECT_EQ(p.flags & (location_flags::kOrientationValid | location_flags::kOrientationTracked), 0u);
    if (const auto i = mediapipe21_index(joint)) {
      EXPECT_EQ(p.flags, location_flags::kPositionValid | location_flags::kPositionTracked) << kJointNames[j];
      EXPECT_EQ(p.position, lm[*i]) << kJointNames[j];
    } else {
      EXPECT_EQ(p.flags, 0u) << kJointNames[j];
    }
  }
  EXPECT_TRUE(f[Joint::ThumbMetacarpal].position_valid());  // landmark 1
  EXPECT_EQ(f[Joint::ThumbMetacarpal].position, lm[1]);
  EXPECT_FALSE(f[Joint::Palm].position_valid());
  EXPECT_FALSE(f[Joint::IndexMetacarpal].position_valid());
  EXPECT_FALSE(f[Joint::LittleMetacarpal].position_valid());
}

}  // namespace
}  // namespace handloco
