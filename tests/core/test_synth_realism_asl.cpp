// The realism check for the families that have no real Quest pose to be
// compared with (issue 13's coverage families), against the real MediaPipe ASL
// letters they draw: for each frame of a letter, the nearest of many draws of
// the family (reference hand, no noise), both as a position-only source gives
// them (synth/realism.hpp position_only_shape), mean joint distance over the
// 20 joints besides the wrist at the importers' hand size. Families calibrated
// on the Quest poses (fist, flat, v, ...) are printed beside them as the
// baseline of what "realistic" reads like through MediaPipe's depth. Prints the
// table docs/synthesizer.md quotes:
//   ctest --test-dir build/<dir> -R SynthRealismAsl -V
// and bounds it. Skipped when ../shared is absent.

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <map>
#include <string>
#include <vector>

#include "core/shared_data.hpp"
#include "handloco/import/import_source.hpp"
#include "handloco/import/mediapipe_landmarks.hpp"
#include "handloco/synth/kinematics.hpp"
#include "handloco/synth/random.hpp"
#include "handloco/synth/realism.hpp"
#include "handloco/synth/reference_hand.hpp"

namespace handloco::synth {
namespace {

constexpr const char* kAsl = "data/hands/mediapipe_asl_graudt/asl_landmarks_all.csv";
constexpr auto kHandSize = static_cast<float>(kImportedHandSize);
constexpr int kDraws = 300;           // per family
constexpr std::size_t kFrames = 60;   // per letter, evenly spaced through its rows

struct Compared {
  const char* family_name;
  Family family;
  const char* letters;  // the ASL letters the family draws
  bool issue13;         // one of the coverage families (no real Quest pose)
};
constexpr std::array<Compared, 19> kCompared = {{
    {"fist-thumb-under", Family::FistThumbUnder, "MNT", true},
    {"pointing-d", Family::PointingD, "D", true},
    {"o", Family::O, "O", true},
    {"c", Family::C, "C", true},
    {"u", Family::U, "UH", true},
    {"r", Family::R, "R", true},
    {"k", Family::K, "KP", true},
    {"x", Family::X, "X", true},
    {"e", Family::E, "E", true},
    // calibrated on the Quest poses or on their kinematics: the baseline
    {"fist", Family::Fist, "AS", false},
    {"flat", Family::Flat, "B", false},
    {"four", Family::Four, "B", false},
    {"v", Family::V, "V", false},
    {"three", Family::Three, "W", false},
    {"l", Family::L, "L", false},
    {"little-out", Family::LittleOut, "I", false},
    {"shaka", Family::Shaka, "Y", false},
    {"ok", Family::Ok, "F", false},
    {"pointing", Family::Pointing, "D", false},
}};

// Every ASL letter's frames (left hands, as the importer reads them), as shapes.
std::map<char, std::vector<PositionOnlyShape>> read_asl_letters() {
  std::ifstream csv(test::shared_path(kAsl));
  std::string line;
  std::getline(csv, line);  // header
  std::vector<char> letters;
  while (std::getline(csv, line)) letters.push_back(line.empty() ? '?' : line[0]);
  std::map<char, std::vector<HandFrame>> frames;
  const auto source = open_import_source(ImportFormat::MediaPipeAsl, test::shared_path(kAsl), ImportOptions{});
  CaptureRow row;
  std::size_t i = 0;
  while (source->next(row)) frames[letters.at(i++)].push_back(row.frame);
  EXPECT_EQ(i, letters.size()) << "the importer must give one row per data row";
  std::map<char, std::vector<PositionOnlyShape>> out;
  for (const auto& [letter, all] : frames) {
    const std::size_t step = std::max<std::size_t>(1, all.size() / kFrames);
    for (std::size_t k = 0; k < all.size() && out[letter].size() < kFrames; k += step) {
      out[letter].push_back(position_only_shape(all[k], kHandSize));
    }
  }
  return out;
}

// Read once for every test of this file.
const std::map<char, std::vector<PositionOnlyShape>>& asl_letters() {
  static const std::map<char, std::vector<PositionOnlyShape>> letters = read_asl_letters();
  return letters;
}

std::vector<PositionOnlyShape> draws(Family family) {
  Rng rng(4321);
  std::vector<PositionOnlyShape> out;
  for (int i = 0; i < kDraws; ++i) {
    out.push_back(position_only_shape(
        place_hand(pose_right_hand(reference_skeleton(), sample_pose(family, rng)), Pose{}, Hand::Right, 0), kHandSize));
  }
  return out;
}

// The draw nearest a real frame (mean joint distance).
const PositionOnlyShape& nearest_draw(const std::vector<PositionOnlyShape>& drawn, const PositionOnlyShape& real) {
  const PositionOnlyShape* best = &drawn.front();
  float best_mm = shape_mean_distance_mm(*best, real);
  for (const PositionOnlyShape& d : drawn) {
    const float mm = shape_mean_distance_mm(d, real);
    if (mm < best_mm) best = &d, best_mm = mm;
  }
  return *best;
}

// The median over a letter's frames of the nearest draw's mean distance (mm).
float median_nearest(const std::vector<PositionOnlyShape>& drawn, const std::vector<PositionOnlyShape>& real) {
  std::vector<float> nearest;
  for (const PositionOnlyShape& r : real) nearest.push_back(shape_mean_distance_mm(nearest_draw(drawn, r), r));
  std::nth_element(nearest.begin(), nearest.begin() + static_cast<std::ptrdiff_t>(nearest.size() / 2), nearest.end());
  return nearest[nearest.size() / 2];
}

TEST(SynthRealismAsl, EachFamilyIsNearestToTheLettersItDraws) {
  HANDLOCO_REQUIRE_SHARED(kAsl);
  const auto& letters = asl_letters();
  ASSERT_EQ(letters.size(), 26u);
  std::printf("\n| family | its letters | median nearest-draw mean mm (its letter) | nearest other letter: mm | "
              "its letter's rank of 26 |\n|---|---|---|---|---|\n");
  for (const Compared& c : kCompared) {
    const std::vector<PositionOnlyShape> drawn = draws(c.family);
    std::vector<std::pair<float, char>> by_letter;
    for (const auto& [letter, shapes] : letters) by_letter.emplace_back(median_nearest(drawn, shapes), letter);
    std::sort(by_letter.begin(), by_letter.end());
    const std::string own = c.letters;
    std::string own_text, other_text;
    std::size_t best_rank = by_letter.size();
    float best_own = 1e9f;
    for (std::size_t rank = 0; rank < by_letter.size(); ++rank) {
      const auto [mm, letter] = by_letter[rank];
      char buf[32];
      std::snprintf(buf, sizeof buf, "%c %.1f", letter, static_cast<double>(mm));
      if (own.find(letter) != std::string::npos) {
        own_text += (own_text.empty() ? "" : ", ") + std::string(buf) + " (#" + std::to_string(rank + 1) + ")";
        best_rank = std::min(best_rank, rank + 1);
        best_own = std::min(best_own, mm);
      } else if (other_text.empty()) {
        other_text = buf;
      }
    }
    std::printf("| %s%s | %s | %s | %s | %zu |\n", c.family_name, c.issue13 ? "" : " (baseline)", c.letters,
                own_text.c_str(), other_text.c_str(), best_rank);
    // Bounds (docs/synthesizer.md, "Realism against real ASL letters"). What
    // MediaPipe's depth lets one tell: a family that draws the wrong shape has
    // its letter far down the 26; a slip of a few millimetres is the Quest
    // check's to catch (test_synth_realism.cpp). Measured: every family's
    // nearest own letter ranks 1-5 (x and the baseline shaka 5), at 8.3-20.0 mm
    // for the coverage families, 9.5-24.5 mm for the baseline.
    EXPECT_LE(best_rank, 5u) << c.family_name;
    if (c.issue13) {
      EXPECT_LT(best_own, 22.0f) << c.family_name;
    }
  }
}

// The evidence docs/synthesizer.md gives for depth compression: in the real
// ASL fists the curled fingers' middle joints sit toward the back of the hand
// (+Y of the wrist frame) from the fist family's nearest draws, as a depth
// compressed toward the wrist puts them when the fist faces the camera.
TEST(SynthRealismAsl, RealFistsMiddleJointsSitTowardTheBackOfTheHand) {
  HANDLOCO_REQUIRE_SHARED(kAsl);
  const auto& letters = asl_letters();
  const std::vector<PositionOnlyShape> drawn = draws(Family::Fist);
  const auto joints = position_only_joints();
  for (char letter : {'A', 'S'}) {
    std::printf("%c, real minus the fist family's nearest draw, mean (x, y, z) mm:", letter);
    for (Joint j : {Joint::IndexIntermediate, Joint::MiddleIntermediate, Joint::RingIntermediate,
                    Joint::LittleIntermediate}) {
      const auto k = static_cast<std::size_t>(std::find(joints.begin(), joints.end(), j) - joints.begin());
      Eigen::Vector3f sum = Eigen::Vector3f::Zero();
      for (const PositionOnlyShape& real : letters.at(letter)) {
        sum += 1000.0f * (real.positions[k] - nearest_draw(drawn, real).positions[k]);
      }
      const Eigen::Vector3f mean = sum / static_cast<float>(letters.at(letter).size());
      std::printf(" %s (%.0f, %.0f, %.0f)", joint_name(j).data(), static_cast<double>(mean.x()),
                  static_cast<double>(mean.y()), static_cast<double>(mean.z()));
      // measured 9-21 mm (A and S)
      EXPECT_GT(mean.y(), 8.0f) << letter << ' ' << joint_name(j);
    }
    std::printf("\n");
  }
}

TEST(SynthRealismAsl, AShapeIsTheSameForAHandItsMirrorAndItsSize) {
  const HandFrame right = canonical_frame(Family::K);
  Pose somewhere;
  somewhere.position = Eigen::Vector3d(0.2, 1.3, -0.4);
  somewhere.orientation = Eigen::Quaterniond(Eigen::AngleAxisd(1.0, Eigen::Vector3d(1, 2, 3).normalized()));
  HandFrame left = place_hand(pose_right_hand(reference_skeleton(), canonical_pose(Family::K)), somewhere, Hand::Left, 0);
  for (JointPose& joint : left.joints) joint.position = somewhere.position.cast<float>() +
                                                        1.3f * (joint.position - somewhere.position.cast<float>());
  const JointDistance same = shape_distance(position_only_shape(right, kHandSize), position_only_shape(left, kHandSize));
  EXPECT_LT(same.max_mm, 1e-3f);
  EXPECT_EQ(same.joints, 20u);
  const JointDistance far = shape_distance(position_only_shape(canonical_frame(Family::Fist), kHandSize),
                                           position_only_shape(canonical_frame(Family::Flat), kHandSize));
  EXPECT_GT(far.max_mm, 80.0f);
  HandFrame lost = right;
  lost[Joint::RingTip].flags = 0;
  EXPECT_THROW(position_only_shape(lost, kHandSize), std::invalid_argument);
}

}  // namespace
}  // namespace handloco::synth
