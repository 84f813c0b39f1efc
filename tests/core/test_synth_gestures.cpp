// Gesture families, the label rule and the random source.

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <string>

#include <cmath>
#include <map>
#include <set>

#include "core/test_synth_helpers.hpp"
#include "handloco/synth/gestures.hpp"
#include "handloco/synth/pose_rule.hpp"
#include "handloco/synth/random.hpp"

namespace handloco::synth {
namespace {

using test::tip_to_palm_mm;

// ------------------------------------------------------------------ the rule

FingerAngles straight() { return {0.0f, 0.0f, 5.0f, 3.0f}; }
FingerAngles tight() { return {70.0f, 0.0f, 100.0f, 60.0f}; }

HandPose pointing_pose() {
  HandPose p = canonical_pose(Family::Pointing);
  return p;
}

TEST(PoseRule, FingerPredicatesHaveBands) {
  EXPECT_EQ(finger_curled(tight()), Truth::Yes);
  EXPECT_EQ(finger_curled(straight()), Truth::No);
  EXPECT_EQ(finger_curled({40.0f, 0.0f, 90.0f, 60.0f}), Truth::Maybe);  // MCP in 30..45
  EXPECT_EQ(finger_curled({70.0f, 0.0f, 60.0f, 40.0f}), Truth::Maybe);  // PIP in 50..70
  EXPECT_EQ(finger_curled({0.0f, 0.0f, 100.0f, 60.0f}), Truth::No);     // a claw is not curled
  EXPECT_EQ(finger_extended(straight()), Truth::Yes);
  EXPECT_EQ(finger_extended(tight()), Truth::No);
  EXPECT_EQ(finger_extended({40.0f, 0.0f, 10.0f, 6.0f}), Truth::Maybe);
  EXPECT_EQ(finger_extended({10.0f, 0.0f, 40.0f, 26.0f}), Truth::Maybe);
}

TEST(PoseRule, TheRealQuestPosesGetTheirLabels) {
  EXPECT_EQ(label_of(quest_pose_angles(QuestPose::Fist)), "fist");
  EXPECT_EQ(label_of(quest_pose_angles(QuestPose::Point)), "pointing");
  for (QuestPose p : {QuestPose::Flat, QuestPose::Horns, QuestPose::Relax, QuestPose::Shaka, QuestPose::Vulcan}) {
    EXPECT_EQ(label_of(quest_pose_angles(p)), "unknown") << kQuestPoseNames[static_cast<std::size_t>(p)];
  }
}

TEST(PoseRule, IndexPlusAnyOtherFingerExtendedIsNotPointing) {
  Rng rng(21);
  for (int i = 0; i < 300; ++i) {
    HandPose p = sample_pose(Family::Pointing, rng);
    if (classify(p) != GestureClass::Pointing) continue;
    for (Finger other : {Finger::Middle, Finger::Ring, Finger::Little}) {
      HandPose q = p;
      q.finger(other) = straight();
      EXPECT_EQ(classify(q), GestureClass::Unknown) << "index + finger " << static_cast<int>(other);
      q.finger(other) = {38.0f, 0.0f, 40.0f, 26.0f};  // half out: ambiguous, never pointing
      EXPECT_NE(classify(q), GestureClass::Pointing);
    }
  }
}

TEST(PoseRule, ABarelyExtendedIndexIsExcluded) {
  HandPose p = pointing_pose();
  ASSERT_EQ(label_of(p), "pointing");
  p.finger(Finger::Index) = {40.0f, 5.0f, 20.0f, 13.0f};
  EXPECT_EQ(label_of(p), "excluded");
  p.finger(Finger::Index) = {60.0f, 5.0f, 45.0f, 30.0f};  // clearly neither extended nor curled
  EXPECT_EQ(label_of(p), "unknown");
}

TEST(PoseRule, TheThumbSeparatesFistFromThumbsUpAndPointingFromL) {
  HandPose fist = canonical_pose(Family::Fist);
  ASSERT_EQ(label_of(fist), "fist");
  fist.thumb = canonical_pose(Family::ThumbsUp).thumb;
  EXPECT_LE(thumb_radial_angle(fist), kPoseRule.thumb_out_deg);
  EXPECT_EQ(label_of(fist), "unknown");
  HandPose point = pointing_pose();
  point.thumb = canonical_pose(Family::L).thumb;
  EXPECT_LE(thumb_radial_angle(point), kPoseRule.l_deg);
  EXPECT_EQ(label_of(point), "unknown");
  // The real pointing hand's thumb is out, 45 degrees from the radial axis: still pointing.
  EXPECT_NEAR(thumb_radial_angle(quest_pose_angles(QuestPose::Point)), 45.0f, 3.0f);
}

// ---------------------------------------------------------------- families

TEST(Families, NamesParseAndClassesExpand) {
  for (const FamilyInfo& info : kFamilies) {
    EXPECT_EQ(family_from_name(info.name), info.family);
    EXPECT_EQ(&family_info(info.family), &info);
  }
  EXPECT_EQ(parse_families("fist,pointing").size(), 2u);
  const auto unknown = parse_families("unknown");
  const auto motion = std::count_if(kFamilies.begin(), kFamilies.end(),
                                    [](const FamilyInfo& info) { return info.target != GestureClass::Unknown; });
  EXPECT_EQ(motion, 7);  // fist, fist-loose, fist-thumb-under, pointing, pointing-d, pointing-loose, pointing-uneven
  // curl-sweep and index-bent, the families labelled by the rule alone, are in no class's group.
  EXPECT_EQ(unknown.size(), kFamilies.size() - static_cast<std::size_t>(motion) - 2);
  for (Family f : unknown) EXPECT_EQ(family_info(f).target, GestureClass::Unknown);
  EXPECT_EQ(std::count(unknown.begin(), unknown.end(), Family::CurlSweep), 0);
  EXPECT_EQ(std::count(unknown.begin(), unknown.end(), Family::IndexBent), 0);
  EXPECT_EQ(parse_families("curl-sweep"), std::vector<Family>{Family::CurlSweep});
  const auto hard = parse_families("hard-negatives,horns");
  for (Family f : hard) EXPECT_TRUE(family_info(f).hard_negative);
  EXPECT_THROW(parse_families("fist,nonsense"), std::invalid_argument);
  EXPECT_THROW(parse_families(""), std::invalid_argument);
}

TEST(Families, TheBalancedMixGivesEachClassAThirdAndHardNegativesDoubleWeight) {
  const FamilyMix mix = FamilyMix::all();
  std::map<GestureClass, double> by_class;
  double hard = 0.0, easy = 0.0;
  std::size_t n_hard = 0, n_easy = 0;
  for (std::size_t i = 0; i < mix.families.size(); ++i) {
    const FamilyInfo& info = family_info(mix.families[i]);
    by_class[info.target] += mix.weights[i];
    if (info.target == GestureClass::Unknown) {
      (info.hard_negative ? hard : easy) += mix.weights[i];
      ++(info.hard_negative ? n_hard : n_easy);
    }
  }
  EXPECT_NEAR(by_class[GestureClass::Fist], 1.0, 1e-9);
  EXPECT_NEAR(by_class[GestureClass::Pointing], 1.0, 1e-9);
  EXPECT_NEAR(by_class[GestureClass::Unknown], 1.0, 1e-9);
  EXPECT_NEAR((hard / static_cast<double>(n_hard)) / (easy / static_cast<double>(n_easy)), 2.0, 1e-9);
  Rng rng(1);
  std::map<GestureClass, int> drawn;
  for (int i = 0; i < 30000; ++i) ++drawn[family_info(mix.draw(rng)).target];
  for (const auto& [c, n] : drawn) EXPECT_NEAR(n / 30000.0, 1.0 / 3.0, 0.015) << class_label(c);
}

TEST(Families, SamplesGetTheirFamilysClassOrExcludedAndMostlyTheClass) {
  Rng rng(23);
  for (const FamilyInfo& info : kFamilies) {
    int labelled = 0;
    const int n = 1000;
    for (int i = 0; i < n; ++i) {
      const HandPose p = sample_pose(info.family, rng);
      const std::string_view label = family_label(info.family, p);
      if (info.labelled_by_rule) {
        const auto c = classify(p);
        ASSERT_EQ(label, c ? class_label(*c) : kExcludedLabel) << info.name;
      } else {
        ASSERT_TRUE(label == class_label(info.target) || label == kExcludedLabel) << info.name;
      }
      if (label != kExcludedLabel) {
        ++labelled;
        if (!info.labelled_by_rule) {
          EXPECT_EQ(classify(p), info.target);
        }
      }
    }
    // Families aim at their class; a few stray into the boundary bands
    // (fist and pointing on purpose, 10 % of draws; measured: fist 94 %,
    // pointing 96 %, every other family >= 90 % but half-curl, 33 %).
    std::printf("%-18s %-8s labelled %4d of %d\n", std::string(info.name).c_str(),
                std::string(class_label(info.target)).c_str(), labelled, n);
    // half-curl sits on the pointing boundary by design (docs/synthesizer.md, measured 330).
    // curl-sweep sweeps across every band between the classes (measured 613).
    int least = info.family == Family::HalfCurl ? 250 : (info.family == Family::RandomCurl ? 900 : 850);
    if (info.family == Family::CurlSweep) least = 550;
    EXPECT_GE(labelled, least) << info.name;
  }
}

TEST(Families, CanonicalPosesOfTheRealFamiliesAreTheRealPoses) {
  const auto same = [](const HandPose& a, const HandPose& b) {
    for (std::size_t i = 0; i < kLongFingerCount; ++i) {
      if (std::abs(a.fingers[i].mcp_flexion - b.fingers[i].mcp_flexion) > 1e-3f ||
          std::abs(a.fingers[i].pip_flexion - b.fingers[i].pip_flexion) > 1e-3f ||
          std::abs(a.fingers[i].dip_flexion - b.fingers[i].dip_flexion) > 1e-3f ||
          std::abs(a.fingers[i].mcp_abduction - b.fingers[i].mcp_abduction) > 1e-3f) {
        return false;
      }
    }
    return std::abs(a.thumb.cmc_flexion - b.thumb.cmc_flexion) < 1e-3f &&
           std::abs(a.thumb.ip_flexion - b.thumb.ip_flexion) < 1e-3f;
  };
  EXPECT_TRUE(same(canonical_pose(Family::Fist), quest_pose_angles(QuestPose::Fist)));
  EXPECT_TRUE(same(canonical_pose(Family::Pointing), quest_pose_angles(QuestPose::Point)));
  EXPECT_TRUE(same(canonical_pose(Family::Flat), quest_pose_angles(QuestPose::Flat)));
  EXPECT_TRUE(same(canonical_pose(Family::Horns), quest_pose_angles(QuestPose::Horns)));
  EXPECT_TRUE(same(canonical_pose(Family::Shaka), quest_pose_angles(QuestPose::Shaka)));
  EXPECT_TRUE(same(canonical_pose(Family::Vulcan), quest_pose_angles(QuestPose::Vulcan)));
  EXPECT_TRUE(same(canonical_pose(Family::Relaxed), quest_pose_angles(QuestPose::Relax)));
}

// Family shapes, on every labelled draw (reference hand): which fingertips
// are far from the palm (an extended finger: >= 75 mm) and which near (a
// curled one: <= 70 mm). On the reference hand a straight middle finger's
// tip is 123 mm from the palm joint, the real fist's fingertips 22-37 mm,
// a finger at the rule's "curled" threshold (MCP 45, PIP 70) about 67 mm,
// the real shaka's bent little finger 87 mm (its draws reach 79).
struct Shape {
  Family family;
  std::set<Finger> far;
  std::set<Finger> near;
  float near_mm = 70.0f;  // folded, not curled (pointing's others down to resting on the thumb): further out
};

// Issue 30: the points Monado's hand model makes, which the other pointing families miss.
TEST(Families, PointingUnevenFoldsTheOtherFingersUnevenlyAndDownToTheRulesBand) {
  Rng rng(31);
  int points = 0, barely = 0, uneven = 0, bent_index = 0;
  for (int i = 0; i < 2000; ++i) {
    const HandPose p = sample_pose(Family::PointingUneven, rng);
    if (family_label(Family::PointingUneven, p) != "pointing") continue;
    ++points;
    float least_pip = 180.0f, least_mcp = 180.0f, most_mcp = -180.0f;
    for (Finger f : {Finger::Middle, Finger::Ring, Finger::Little}) {
      least_pip = std::min(least_pip, p.finger(f).pip_flexion);
      least_mcp = std::min(least_mcp, p.finger(f).mcp_flexion);
      most_mcp = std::max(most_mcp, p.finger(f).mcp_flexion);
    }
    barely += least_pip < 50.0f;           // a finger under the pointing family's tightest fold
    uneven += most_mcp - least_mcp > 30.0f;  // the three not alike
    bent_index += p.finger(Finger::Index).mcp_flexion > 15.0f;
  }
  std::printf("pointing-uneven: %d points of 2000; a finger barely folded %d, uneven %d, index bent > 15 deg %d\n",
              points, barely, uneven, bent_index);
  EXPECT_GE(points, 1400);
  EXPECT_GE(barely, points / 4);
  EXPECT_GE(uneven, points / 4);
  EXPECT_GE(bent_index, points / 10);
}

TEST(Families, CurlSweepIsLabelledByTheRuleAndCrossesEveryClass) {
  Rng rng(37);
  std::map<std::string_view, int> labels;
  for (int i = 0; i < 3000; ++i) {
    const HandPose p = sample_pose(Family::CurlSweep, rng);
    const std::string_view label = family_label(Family::CurlSweep, p);
    const auto c = classify(p);
    EXPECT_EQ(label, c ? class_label(*c) : kExcludedLabel);
    ++labels[label];
  }
  std::printf("curl-sweep, 3000 draws: fist %d, pointing %d, unknown %d, excluded %d\n", labels["fist"],
              labels["pointing"], labels["unknown"], labels["excluded"]);
  EXPECT_GE(labels["fist"], 15);
  EXPECT_GE(labels["pointing"], 150);
  EXPECT_GE(labels["unknown"], 1000);
  EXPECT_GE(labels["excluded"], 300);  // the bands: the sweep crosses them
}

// A point in every finger but the index, which is bent at the knuckle past the rule's
// "extended" band and straight after it: unknown to the rule, never a motion.
TEST(Families, IndexBentIsAPointWithTheIndexBentAtTheKnuckleAndTheRuleCallsItUnknown) {
  Rng rng(38);
  std::map<std::string_view, int> labels;
  for (int i = 0; i < 2000; ++i) {
    const HandPose p = sample_pose(Family::IndexBent, rng);
    const FingerAngles& index = p.finger(Finger::Index);
    EXPECT_GE(index.mcp_flexion, 50.0f);
    EXPECT_LE(index.pip_flexion, 25.0f);
    ++labels[family_label(Family::IndexBent, p)];
  }
  std::printf("index-bent, 2000 draws: fist %d, pointing %d, unknown %d, excluded %d\n", labels["fist"],
              labels["pointing"], labels["unknown"], labels["excluded"]);
  EXPECT_EQ(labels["fist"] + labels["pointing"], 0);
  EXPECT_GE(labels["unknown"], 1900);
}

TEST(Families, FingertipsAreWhereTheGestureSaysTheyAre) {
  using F = Finger;
  const std::vector<Shape> shapes = {
      {Family::Fist, {}, {F::Index, F::Middle, F::Ring, F::Little}},
      {Family::Pointing, {F::Index}, {F::Middle, F::Ring, F::Little}, 80.0f},
      // D: the others rest on the thumb, half folded: between curled (70) and extended (75 and more).
      {Family::PointingD, {F::Index}, {F::Middle, F::Ring, F::Little}, 95.0f},
      {Family::PointingLoose, {F::Index}, {F::Middle, F::Ring, F::Little}, 80.0f},
      // Down to barely folded (the bottom of the rule's band): further out than D.
      {Family::PointingUneven, {F::Index}, {F::Middle, F::Ring, F::Little}, 105.0f},
      {Family::FistLoose, {}, {F::Index, F::Middle, F::Ring, F::Little}},
      {Family::FistThumbUnder, {}, {F::Index, F::Middle, F::Ring, F::Little}},
      {Family::U, {F::Index, F::Middle}, {F::Ring, F::Little}},
      {Family::K, {F::Index}, {F::Ring, F::Little}},
      {Family::X, {}, {F::Middle, F::Ring, F::Little}},
      {Family::Open, {F::Thumb, F::Index, F::Middle, F::Ring, F::Little}, {}},
      {Family::Flat, {F::Index, F::Middle, F::Ring, F::Little}, {}},
      {Family::V, {F::Index, F::Middle}, {F::Ring, F::Little}},
      {Family::Three, {F::Index, F::Middle, F::Ring}, {F::Little}},
      {Family::Four, {F::Index, F::Middle, F::Ring, F::Little}, {}},
      {Family::Horns, {F::Index, F::Little}, {F::Middle, F::Ring}},
      {Family::Shaka, {F::Little}, {F::Middle, F::Ring}},
      {Family::ThumbsUp, {F::Thumb}, {F::Index, F::Middle, F::Ring, F::Little}},
      {Family::L, {F::Thumb, F::Index}, {F::Middle, F::Ring, F::Little}},
      {Family::MiddleFinger, {F::Middle}, {F::Index, F::Ring, F::Little}},
      {Family::RingOut, {F::Ring}, {F::Index}},
      {Family::LittleOut, {F::Little}, {F::Index, F::Middle, F::Ring}},
  };
  Rng rng(29);
  for (const Shape& s : shapes) {
    for (int i = 0; i < 300; ++i) {
      const HandPose p = sample_pose(s.family, rng);
      if (family_label(s.family, p) == kExcludedLabel) continue;
      const HandJoints j = test::on_reference(p);
      for (Finger f : s.far) EXPECT_GE(tip_to_palm_mm(j, f), 75.0f) << family_info(s.family).name << " finger " << int(f);
      for (Finger f : s.near) EXPECT_LE(tip_to_palm_mm(j, f), s.near_mm) << family_info(s.family).name << " finger " << int(f);
    }
  }
}

TEST(Families, PinchesBringTheThumbAndIndexTipsTogether) {
  Rng rng(31);
  int close = 0;
  for (int i = 0; i < 500; ++i) {
    for (Family f : {Family::Pinch, Family::Ok}) {
      const HandJoints j = test::on_reference(sample_pose(f, rng));
      const float gap = (test::at(j, Joint::ThumbTip).position - test::at(j, Joint::IndexTip).position).norm();
      if (gap < 0.02f) ++close;
    }
  }
  EXPECT_GE(close, 990);  // a draw gives up after 64 tries; that is rare
}

TEST(Families, FistThumbVariantsAllOccur) {
  // Over, beside, tucked in: the thumb tip on the far side of the fingers
  // (x > 0), beside the index (x < -30 mm), or under the fingers, inside.
  Rng rng(37);
  int over = 0, beside = 0, inside = 0;
  for (int i = 0; i < 1000; ++i) {
    const HandJoints j = test::on_reference(sample_pose(Family::Fist, rng));
    const Eigen::Vector3f tip = 1000.0f * test::at(j, Joint::ThumbTip).position;
    if (tip.x() < -30.0f) ++beside;
    else if (tip.x() > 15.0f) ++inside;
    else ++over;
  }
  EXPECT_GT(over, 200);
  EXPECT_GT(beside, 200);
  EXPECT_GT(inside, 100);
}

// ------------------------------------------------------------------ random

TEST(SynthRandom, SameSeedSameNumbersAndSaneDistributions) {
  Rng a(99), b(99), c(100);
  bool differs = false;
  for (int i = 0; i < 100; ++i) {
    const double x = a.normal();
    EXPECT_EQ(x, b.normal());
    differs |= x != c.normal();
  }
  EXPECT_TRUE(differs);
  Rng r(7);
  double sum = 0, sq = 0;
  const int n = 200000;
  for (int i = 0; i < n; ++i) {
    const double x = r.normal(2.0, 3.0);
    sum += x, sq += x * x;
  }
  const double mean = sum / n, sd = std::sqrt(sq / n - mean * mean);
  EXPECT_NEAR(mean, 2.0, 0.03);
  EXPECT_NEAR(sd, 3.0, 0.03);
  std::array<int, 7> hits{};
  for (int i = 0; i < 70000; ++i) ++hits[r.index(7)];
  for (int h : hits) EXPECT_NEAR(h, 10000, 400);
  for (int i = 0; i < 10000; ++i) {
    const double u = r.uniform(-1.0, 2.0);
    EXPECT_GE(u, -1.0);
    EXPECT_LT(u, 2.0);
    const double t = r.truncated_normal(0.0, 1.0, -0.5, 0.5);
    EXPECT_GE(t, -0.5);
    EXPECT_LE(t, 0.5);
  }
  // Derived streams differ from each other and from their parent seed.
  EXPECT_NE(Rng::derived(1, 1).bits(), Rng::derived(1, 2).bits());
  EXPECT_NE(Rng::derived(1, 1).bits(), Rng(1).bits());
}

TEST(SynthRandom, TheCentredSourceAnswersWithMiddles) {
  Rng c = Rng::centred();
  EXPECT_EQ(c.uniform(2.0, 4.0), 3.0);
  EXPECT_EQ(c.normal(5.0, 2.0), 5.0);
  EXPECT_EQ(c.index(9), 0u);
  const std::array<double, 3> w = {0.2, 0.5, 0.3};
  EXPECT_EQ(c.weighted(w), 1u);
  EXPECT_FALSE(c.chance(0.3));
  EXPECT_TRUE(c.chance(0.7));
}

}  // namespace
}  // namespace handloco::synth
