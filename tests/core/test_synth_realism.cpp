// The realism check: synthetic fist / pointing / flat / horns / shaka (the
// families' canonical poses on the reference hand, no noise) against the real
// Quest poses, joint by joint, wrist-relative, left hands mirrored to right.
// Prints the table that docs/synthesizer.md and the model card quote:
//   ctest --test-dir build/<dir> -R SynthRealism -V
// and bounds it, so that a regression in the kinematics or the calibration
// fails.

#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <map>
#include <sstream>

#include "core/shared_data.hpp"
#include "handloco/io/capture_reader.hpp"
#include "handloco/synth/kinematics.hpp"
#include "handloco/synth/random.hpp"
#include "handloco/synth/realism.hpp"
#include "handloco/synth/reference_hand.hpp"

namespace handloco::synth {
namespace {

using test::kQuestPoses;
constexpr const char* kQuestNamed = "data/hands/quest_handywork/handywork_poses_joints.csv";

// (pose name, hand) -> the real frame. The capture's rows carry only class
// labels, so each is named by the WebXR dump's pose whose joints it matches.
std::map<std::pair<std::string, Hand>, HandFrame> real_poses() {
  std::map<std::pair<std::string, std::string>, std::array<Eigen::Vector3f, kJointCount>> named;
  std::ifstream in(test::shared_path(kQuestNamed));
  std::string line;
  std::getline(in, line);
  while (std::getline(in, line)) {
    std::vector<std::string> c;
    std::stringstream ss(line);
    std::string cell;
    while (std::getline(ss, cell, ',')) c.push_back(cell);
    if (c.size() >= 8) named[{c[0], c[1]}][std::stoul(c[3])] = {std::stof(c[5]), std::stof(c[6]), std::stof(c[7])};
  }
  std::map<std::pair<std::string, Hand>, HandFrame> out;
  for (const CaptureRow& row : read_capture(test::shared_path(kQuestPoses))) {
    for (const auto& [key, joints] : named) {
      if (key.second != hand_name(row.frame.hand)) continue;
      float worst = 0.0f;
      for (std::size_t j = 1; j < kJointCount; ++j) worst = std::max(worst, (joints[j] - row.frame.joints[j].position).norm());
      if (worst < 1e-5f) out[{key.first, row.frame.hand}] = row.frame;
    }
  }
  return out;
}

struct Compared {
  const char* synthetic;
  Family family;
  const char* real;
};
constexpr std::array<Compared, 5> kCompared = {{
    {"fist", Family::Fist, "fist"},
    {"pointing", Family::Pointing, "point"},
    {"flat", Family::Flat, "flat"},
    {"horns", Family::Horns, "horns"},
    {"shaka", Family::Shaka, "shaka"},
}};

// The nearest of many draws of the family (reference hand, no noise): does
// the family's spread cover the real pose?
JointDistance nearest_draw(Family family, const HandFrame& real, int draws) {
  Rng rng(1234);
  JointDistance best;
  best.mean_mm = 1e9f;
  for (int i = 0; i < draws; ++i) {
    const HandFrame f = place_hand(pose_right_hand(reference_skeleton(), sample_pose(family, rng)), Pose{}, Hand::Right, 0);
    const JointDistance d = joint_distance(f, real);
    if (d.mean_mm < best.mean_mm) best = d;
  }
  return best;
}

TEST(SynthRealism, CanonicalPosesAreMillimetresFromTheRealOnes) {
  HANDLOCO_REQUIRE_SHARED(kQuestPoses);
  const auto real = real_poses();
  ASSERT_EQ(real.size(), 14u);
  std::printf("\n| pose | real hand | mean mm | max mm | worst joint | nearest of 2000 draws: mean / max mm | "
              "real right vs mirrored left: mean / max mm |\n|---|---|---|---|---|---|---|\n");
  float worst_mean = 0.0f;
  for (const Compared& c : kCompared) {
    const HandFrame synthetic = canonical_frame(c.family);
    for (Hand h : {Hand::Right, Hand::Left}) {
      const HandFrame& r = real.at({c.real, h});
      const JointDistance d = joint_distance(synthetic, r);
      const JointDistance n = nearest_draw(c.family, r, 2000);
      const JointDistance lr = joint_distance(real.at({c.real, Hand::Right}), real.at({c.real, Hand::Left}));
      EXPECT_EQ(d.joints, 24u);  // all but the wrist (the origin) and the palm (not in the real data)
      std::printf("| %s | %s | %.1f | %.1f | %s | %.1f / %.1f | %.1f / %.1f |\n", c.synthetic, hand_name(h).data(),
                  static_cast<double>(d.mean_mm), static_cast<double>(d.max_mm), joint_name(d.worst).data(),
                  static_cast<double>(n.mean_mm), static_cast<double>(n.max_mm), static_cast<double>(lr.mean_mm),
                  static_cast<double>(lr.max_mm));
      worst_mean = std::max(worst_mean, d.mean_mm);
      // Bounds (docs/synthesizer.md, "Realism"). The canonical pose is the
      // mean of the fits to the real right and mirrored left hand, so it
      // cannot be nearer either than half their own difference; the fit adds
      // up to 2.7 mm (test_synth_calibration). Measured: mean <= 3.3 mm, and
      // max <= half the right-left max + 1.5 mm (the largest, shaka's little
      // fingertip at 22.8 mm: the two real hands bend that finger 37 degrees
      // apart). The bounds leave 1.7 mm and 3.5 mm: a sign or axis slip in
      // the kinematics moves fingertips by 10 mm and more.
      EXPECT_LT(d.mean_mm, 5.0f) << c.synthetic << " " << hand_name(h);
      EXPECT_LT(d.max_mm, 0.5f * lr.max_mm + 5.0f) << c.synthetic << " " << hand_name(h);
      // The family's spread covers the real pose: some draw comes within a
      // few millimetres too (measured <= 2.2 mm mean).
      EXPECT_LT(n.mean_mm, 3.0f) << c.synthetic;
    }
  }
  std::printf("worst mean %.1f mm\n", static_cast<double>(worst_mean));
}

TEST(SynthRealism, JointDistanceIsZeroForAHandAndItsMirrorImage) {
  const HandFrame right = canonical_frame(Family::Horns);
  Pose somewhere;
  somewhere.position = Eigen::Vector3d(0.2, 1.3, -0.4);
  somewhere.orientation = Eigen::Quaterniond(Eigen::AngleAxisd(1.0, Eigen::Vector3d(1, 2, 3).normalized()));
  const HandFrame left = place_hand(pose_right_hand(reference_skeleton(), canonical_pose(Family::Horns)), somewhere,
                                    Hand::Left, 0);
  const JointDistance d = joint_distance(right, left);
  EXPECT_LT(d.max_mm, 1e-3f);
  EXPECT_EQ(d.joints, 25u);
  const JointDistance far = joint_distance(canonical_frame(Family::Fist), canonical_frame(Family::Flat));
  EXPECT_GT(far.max_mm, 80.0f);
}

}  // namespace
}  // namespace handloco::synth
