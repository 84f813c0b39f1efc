// Synthesized frames through the feature pipeline: every frame the
// synthesizer means to be usable is, in every feature set the build knows.

#include <gtest/gtest.h>

#include <vector>

#include "handloco/pipe/features.hpp"
#include "handloco/hand/layouts.hpp"
#include "handloco/synth/frames.hpp"
#include "handloco/synth/sequence.hpp"

namespace handloco::synth {
namespace {

// Did the tracker noise take a bit away that `info`'s extraction needs?
bool deliberately_unusable(const HandFrame& f, const FeatureSetInfo& info) {
  if (!f.active) return true;
  const std::uint32_t need = info.needs_orientations
                                 ? (location_flags::kPositionValid | location_flags::kOrientationValid)
                                 : location_flags::kPositionValid;
  for (const JointPose& j : f.joints) {
    if ((j.flags & need) != need) return true;
  }
  return false;
}

void check_all_sets(const std::vector<CaptureRow>& rows) {
  for (const FeatureSetInfo& info : kFeatureSets) {
    const FeatureExtractor fx(info.name);
    std::vector<float> v(fx.width());
    std::size_t ok = 0, unusable = 0;
    for (const CaptureRow& row : rows) {
      const FeatureStatus s = fx.extract(row.frame, v.data());
      if (deliberately_unusable(row.frame, info)) {
        ++unusable;
        continue;  // may or may not be usable: a set need not read every joint
      }
      ASSERT_EQ(s, FeatureStatus::Ok) << info.name << " at t " << row.frame.t_ns;
      ++ok;
    }
    EXPECT_GT(ok, rows.size() * 9 / 10) << info.name;
    std::cout << info.name << ": " << ok << " frames Ok, " << unusable << " with deliberately invalid joints or no hand\n";
  }
}

TEST(SynthFeatures, IndependentFramesAreAllUsable) {
  FrameSynthOptions o;
  o.seed = 41;
  o.frames = 3000;
  std::vector<CaptureRow> rows;
  synthesize_frames(o, [&](const CaptureRow& r, std::optional<Family>) { rows.push_back(r); });
  ASSERT_EQ(rows.size(), 6000u);
  check_all_sets(rows);
  // paper168 needs only its 22 joints: an invalid palm, say, does not matter,
  // and with no noise at all every frame is usable.
  o.noise = TrackerNoise::none();
  rows.clear();
  synthesize_frames(o, [&](const CaptureRow& r, std::optional<Family>) { rows.push_back(r); });
  const FeatureExtractor fx("paper168");
  std::vector<float> v(fx.width());
  for (const CaptureRow& row : rows) ASSERT_EQ(fx.extract(row.frame, v.data()), FeatureStatus::Ok);
}

TEST(SynthFeatures, SequenceFramesAreUsableExceptDropouts) {
  SequenceOptions o;
  o.seed = 43;
  o.duration_s = 30.0;
  o.noise.dropouts_per_second = 0.2;
  const Sequence seq = random_sequence(o);
  std::vector<CaptureRow> rows;
  render_sequence(seq, o.noise, 43, [&](const CaptureRow& r, std::optional<Family>) { rows.push_back(r); });
  check_all_sets(rows);
  const FeatureExtractor fx("paper168");
  std::vector<float> v(fx.width());
  for (const CaptureRow& row : rows) {
    if (!row.frame.active) {
      EXPECT_EQ(fx.extract(row.frame, v.data()), FeatureStatus::HandInactive);
    }
  }
}

}  // namespace
}  // namespace handloco::synth
