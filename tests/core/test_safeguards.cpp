// The two safeguards issue 13 compares, as `handloco eval` measures them:
// the out-of-distribution gate (learn/ood_gate.hpp) and the interlock inside
// evaluate_model, whose figures are the pipe's with the MLP's beside them.

#include <gtest/gtest.h>

#include <filesystem>

#include "handloco/learn/evaluation.hpp"
#include "handloco/learn/ood_gate.hpp"
#include "handloco/pipe/features.hpp"
#include "handloco/pipe/model_file.hpp"
#include "handloco/synth/gestures.hpp"
#include "handloco/synth/kinematics.hpp"
#include "handloco/synth/random.hpp"
#include "handloco/synth/reference_hand.hpp"
#include "handloco/synth/skeleton.hpp"

namespace handloco {
namespace {

using synth::Family;

HandFrame hand_of(const synth::HandPose& pose) {
  return synth::place_hand(synth::pose_right_hand(synth::reference_skeleton(), pose), Pose{}, Hand::Right, 0);
}

// Frames drawn from families, labelled by the families' classes (excluded draws skipped).
LabelledDataset data_of(std::string_view feature_set, const std::vector<std::pair<Family, int>>& families, int per_family,
                        std::uint64_t seed) {
  const FeatureExtractor extractor(feature_set);
  synth::Rng rng(seed);
  LabelledDataset data;
  data.feature_set = std::string(feature_set);
  data.classes = {"fist", "pointing", "unknown"};
  std::vector<float> values;
  std::vector<float> scratch(extractor.width());
  for (const auto& [family, label] : families) {
    for (int i = 0; i < per_family; ++i) {
      const synth::HandPose pose = synth::sample_pose(family, rng);
      if (synth::family_label(family, pose) == synth::kExcludedLabel) continue;
      const HandFrame frame = hand_of(pose);
      if (extractor.extract(frame, scratch.data()) != FeatureStatus::Ok) continue;
      values.insert(values.end(), scratch.begin(), scratch.end());
      data.finger_flexion.push_back(long_finger_flexion(frame));
      data.labels.push_back(label);
    }
  }
  const auto n = static_cast<Eigen::Index>(data.labels.size());
  data.features = Eigen::Map<Eigen::MatrixXf>(values.data(), static_cast<Eigen::Index>(extractor.width()), n);
  return data;
}

GestureModel shipped(const char* name) {
  return load_model(std::filesystem::path(HANDLOCO_SOURCE_DIR) / "assets" / "models" / name);
}

const std::vector<std::pair<Family, int>> kThreeClasses = {
    {Family::Fist, 0}, {Family::Pointing, 1}, {Family::Open, 2}, {Family::V, 2}, {Family::Relaxed, 2}};

TEST(OodGate, LetsTheReferenceThroughAsAskedAndRefusesHandsFarFromIt) {
  const GestureModel model = shipped("gesture-position.json");
  const LabelledDataset reference = data_of(model.feature_set, kThreeClasses, 400, 3);
  const OodGate gate(model, reference, 0.99);
  std::size_t passed = 0;
  for (std::size_t i = 0; i < reference.frames(); ++i) {
    const int c = reference.labels[i];
    passed += gate.allows(reference.features.col(static_cast<Eigen::Index>(i)).data(), c) ? 1 : 0;
    EXPECT_GT(gate.threshold(c), 0.0);
  }
  const double share = static_cast<double>(passed) / static_cast<double>(reference.frames());
  EXPECT_GE(share, 0.99);
  EXPECT_LT(share, 0.999);  // a keep of 0.99 refuses about one reference frame in a hundred

  // New draws of the same families mostly pass; a hand the reference never showed does not.
  const LabelledDataset fresh = data_of(model.feature_set, {{Family::Fist, 0}}, 300, 4);
  std::size_t fresh_passed = 0;
  for (std::size_t i = 0; i < fresh.frames(); ++i) {
    fresh_passed += gate.allows(fresh.features.col(static_cast<Eigen::Index>(i)).data(), 0) ? 1 : 0;
  }
  EXPECT_GE(fresh_passed, fresh.frames() * 95 / 100);
  Eigen::VectorXf stretched = fresh.features.col(0) * 3.0f;
  EXPECT_FALSE(gate.allows(stretched.data(), 0));
  EXPECT_GT(gate.distance(stretched.data(), 0), 10.0 * gate.threshold(0));

  const OodGate everything(model, reference, 1.0);
  for (std::size_t i = 0; i < reference.frames(); ++i) {
    EXPECT_TRUE(everything.allows(reference.features.col(static_cast<Eigen::Index>(i)).data(), reference.labels[i]));
  }
  EXPECT_THROW(OodGate(model, reference, 0.0), std::invalid_argument);
  const LabelledDataset no_pointing = data_of(model.feature_set, {{Family::Fist, 0}, {Family::Open, 2}}, 50, 5);
  EXPECT_THROW(OodGate(model, no_pointing, 0.99), std::invalid_argument);
}

// A model that always answers fist with certainty; its hidden layer is a
// fixed random projection of the features, so the gate has distances to judge.
GestureModel always_fist() {
  DenseLayer hidden;
  synth::Rng rng(11);
  hidden.weights.resize(16, 63);
  for (Eigen::Index i = 0; i < hidden.weights.size(); ++i) hidden.weights(i) = rng.uniformf(-1.0f, 1.0f);
  hidden.bias = Eigen::VectorXf::Constant(16, 2.0f);
  hidden.activation = Activation::ReLU;
  DenseLayer out;
  out.weights = Eigen::MatrixXf::Zero(3, 16);
  out.bias = Eigen::Vector3f(20.0f, 0.0f, 0.0f);
  out.activation = Activation::Softmax;
  return GestureModel("position", Eigen::VectorXf::Zero(63), Eigen::VectorXf::Ones(63), {"fist", "pointing", "unknown"},
                      Mlp({hidden, out}));
}

TEST(SafeguardEvaluation, ThePipesFiguresCountTheVetoesAndTheMlpsStandBeside) {
  const GestureModel model = always_fist();
  const LabelledDataset data = data_of(model.feature_set, {{Family::Fist, 0}, {Family::Open, 2}, {Family::V, 2}}, 200, 6);
  std::int64_t fists = 0;
  for (int label : data.labels) fists += label == 0 ? 1 : 0;
  const auto still = static_cast<std::int64_t>(data.frames()) - fists;

  Safeguard interlock;
  interlock.interlock = InterlockParams{};
  const ModelEvaluation guarded = evaluate_model(model, data, 0.9, interlock);
  EXPECT_EQ(guarded.safeguard, "interlock");
  ASSERT_TRUE(guarded.mlp);
  EXPECT_DOUBLE_EQ(guarded.mlp->report.accuracy, static_cast<double>(fists) / static_cast<double>(data.frames()));
  EXPECT_EQ(guarded.mlp->operating_point->false_motions, still);
  EXPECT_DOUBLE_EQ(guarded.report.accuracy, 1.0);  // every open hand vetoed, every fist let through
  EXPECT_EQ(guarded.operating_point->false_motions, 0);
  EXPECT_EQ(guarded.operating_point->misses, 0);
  EXPECT_EQ(guarded.vetoed, still);
  EXPECT_EQ(guarded.vetoed_still, still);

  const ModelEvaluation bare = evaluate_model(model, data, 0.9);
  EXPECT_EQ(bare.safeguard, "none");
  EXPECT_FALSE(bare.mlp);
  EXPECT_EQ(bare.report.confusion, guarded.mlp->report.confusion);

  // The gate judges a frame against the class the MLP predicts (always fist
  // here): open hands and V lie far from the reference's fists, fists do not.
  const LabelledDataset reference =
      data_of(model.feature_set, {{Family::Fist, 0}, {Family::Pointing, 1}, {Family::Relaxed, 2}}, 300, 7);
  const OodGate gate(model, reference, 0.995);
  Safeguard ood;
  ood.ood_gate = &gate;
  const ModelEvaluation gated = evaluate_model(model, data, 0.9, ood);
  EXPECT_EQ(gated.safeguard, "ood-gate");
  ASSERT_TRUE(gated.mlp);
  EXPECT_EQ(gated.mlp->report.confusion, guarded.mlp->report.confusion);
  EXPECT_LT(gated.operating_point->false_motions, still / 10);
  EXPECT_LT(gated.operating_point->misses, fists / 10);
  EXPECT_GT(gated.vetoed_still, still * 9 / 10);

  Safeguard both = interlock;
  both.ood_gate = &gate;
  EXPECT_THROW(evaluate_model(model, data, 0.9, both), std::invalid_argument);
  LabelledDataset no_flexion = data;
  no_flexion.finger_flexion.clear();
  EXPECT_THROW(evaluate_model(model, no_flexion, 0.9, interlock), std::invalid_argument);
}

}  // namespace
}  // namespace handloco
