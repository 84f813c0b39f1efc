// The shipped pipe (the models behind the default config's interlock) on the
// real hand sets in ../shared, held to the targets
// (accuracy >= 98.5 % and under 1 % of real still frames starting a motion at
// the gesture filter's enter probability; on ASL issue 13's own: accuracy
// >= 97 % and at most 0.5 % of real unknown frames read as motion at argmax,
// none at the enter probability) where they meet them today, so that CI
// catches a model or a pipe change that loses what was won. Where a model
// misses a target today (letters under 90 %: Z for both models) the figures
// are printed, not asserted: issue 13 is open for them.
// Skipped when ../shared is absent.
//   ctest --test-dir build/<dir> -R RealDataTargets -V

#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <vector>

#include "core/shared_data.hpp"
#include "handloco/import/import_source.hpp"
#include "handloco/io/capture_reader.hpp"
#include "handloco/learn/dataset.hpp"
#include "handloco/learn/evaluation.hpp"
#include "handloco/pipe/config.hpp"
#include "handloco/pipe/model_file.hpp"
#include "handloco/synth/derived_orientations.hpp"
#include "support/test_output.hpp"

namespace handloco {
namespace {

namespace fs = std::filesystem;

constexpr double kAccuracyTarget = 0.985;
constexpr double kFalseMotionTarget = 0.01;
constexpr double kAslAccuracyTarget = 0.97;  // issue 13's, on the real ASL set
constexpr const char* kAsl = "data/hands/mediapipe_asl_graudt/asl_landmarks_all.csv";

struct Scores {
  double accuracy = 0.0;
  OperatingPoint point;      // the pipe's: MLP and interlock
  OperatingPoint mlp_point;  // the MLP alone
  double unknown_as_motion = 0.0;  // the pipe's share of real unknown frames read as fist or pointing at argmax
};

Scores score(const std::string& model_name, const fs::path& capture) {
  const GestureModel model = load_model(fs::path(HANDLOCO_SOURCE_DIR) / "assets" / "models" / model_name);
  const std::vector<fs::path> files{capture};
  const LabelledDataset data = load_labelled_dataset(files, model.feature_set, model.classes);
  const PipelineParams shipped = default_config();
  Safeguard interlock;
  interlock.interlock = shipped.interlock;
  const ModelEvaluation evaluation = evaluate_model(model, data, shipped.filter.enter_probability, interlock);
  Scores s;
  s.accuracy = evaluation.report.accuracy;
  s.point = evaluation.operating_point.value();
  s.mlp_point = evaluation.mlp.value().operating_point.value();
  const auto unknown = static_cast<std::size_t>(model.class_index("unknown"));
  const std::vector<std::int64_t>& row = evaluation.report.confusion[unknown];
  std::int64_t as_motion = 0, total = 0;
  for (std::size_t c = 0; c < row.size(); ++c) {
    total += row[c];
    if (c != unknown) as_motion += row[c];
  }
  s.unknown_as_motion = total > 0 ? static_cast<double>(as_motion) / static_cast<double>(total) : 0.0;
  std::printf("%s on %s: %zu frames, accuracy %.2f %%, false motions %lld of %lld (%.2f %%), misses %lld of %lld "
              "(%.2f %%) at %.2f\n",
              model_name.c_str(), capture.filename().string().c_str(), data.frames(), 100.0 * s.accuracy,
              static_cast<long long>(s.point.false_motions), static_cast<long long>(s.point.still_frames),
              100.0 * s.point.false_motion_rate(), static_cast<long long>(s.point.misses),
              static_cast<long long>(s.point.motion_frames), 100.0 * s.point.miss_rate(), s.point.enter_probability);
  std::printf("  the MLP alone: false motions %lld, misses %lld; the interlock vetoed %lld frames (%lld still)\n",
              static_cast<long long>(s.mlp_point.false_motions), static_cast<long long>(s.mlp_point.misses),
              static_cast<long long>(evaluation.vetoed), static_cast<long long>(evaluation.vetoed_still));
  return s;
}

// The ASL set as a capture, positions only or with derived orientations.
fs::path asl_capture(bool derive) {
  const fs::path out = test::output_dir() / (derive ? "asl-derived.capture.csv" : "asl.capture.csv");
  std::unique_ptr<ImportSource> source =
      open_import_source(ImportFormat::MediaPipeAsl, test::shared_path(kAsl), ImportOptions{});
  if (derive) {
    source = with_frame_transform(std::move(source), [](HandFrame& frame) { derive_orientations(frame); },
                                  "orientations derived from positions");
  }
  import_capture(*source, out, kAsl);
  return out;
}

TEST(RealDataTargets, BothModelsOnTheRealQuestPoses) {
  HANDLOCO_REQUIRE_SHARED(test::kQuestPoses);
  for (const char* model : {"gesture-pose.json", "gesture-position.json"}) {
    const Scores s = score(model, test::shared_path(test::kQuestPoses));
    EXPECT_GE(s.accuracy, kAccuracyTarget) << model;
    EXPECT_EQ(s.point.misses, 0) << model << ": the interlock must not cost a real Quest fist or pointing hand";
    EXPECT_LT(s.point.false_motion_rate(), kFalseMotionTarget) << model;
    EXPECT_EQ(s.point.still_frames, 10) << model;
  }
}

TEST(RealDataTargets, ThePoseModelOnRealAslHandsThroughTheConverter) {
  HANDLOCO_REQUIRE_SHARED(kAsl);
  const Scores s = score("gesture-pose.json", asl_capture(true));
  EXPECT_EQ(s.point.still_frames, 5658);
  // Issue 13's targets this model meets since it trains on synthetic hands as the
  // converter delivers them (scripts/lib/training-sets.sh): accuracy >= 97 %
  // (97.26 %) and at most 0.5 % of real unknown frames read as motion at argmax
  // (3 of 5,658, 0.05 %); and none at 0.9 since the interlock's fist asks for a
  // bent middle joint (docs/interlock.md; J's frames bent at the knuckles alone).
  EXPECT_GE(s.accuracy, kAslAccuracyTarget);
  EXPECT_LE(s.unknown_as_motion, 0.005);
  EXPECT_EQ(s.point.false_motions, 0);
  // Not yet met (issue 13): every letter >= 90 % (Z 182 of 403 at 0.9). Printed above.
}

TEST(RealDataTargets, ThePositionModelOnRealAslHands) {
  HANDLOCO_REQUIRE_SHARED(kAsl);
  const Scores s = score("gesture-position.json", asl_capture(false));
  EXPECT_EQ(s.point.still_frames + s.point.motion_frames, 8480);
  // Issue 13's targets this model meets since it trains on two draws of compressed
  // depth and knuckle-bent hands (scripts/lib/training-sets.sh): accuracy >= 97 %
  // (98.12 %), at most 0.5 % of real unknown frames read as motion at argmax
  // (none of 5,658), and none at 0.9. Not yet met: Z (250 of 403). Printed above.
  EXPECT_GE(s.accuracy, kAslAccuracyTarget);
  EXPECT_LE(s.unknown_as_motion, 0.005);
  EXPECT_EQ(s.point.false_motions, 0);
  EXPECT_LE(s.point.misses, s.mlp_point.misses + s.point.motion_frames / 100);
}

}  // namespace
}  // namespace handloco
