// Hand size and proportions: scaling and sampling skeletons.

#include "handloco/synth/skeleton.hpp"

#include "handloco/synth/random.hpp"
#include "handloco/synth/reference_hand.hpp"

namespace handloco::synth {

HandSkeleton scaled(const HandSkeleton& skeleton, float factor) {
  HandSkeleton s = skeleton;
  for (LongFingerGeometry& g : s.fingers) {
    g.metacarpal_position *= factor;
    for (Eigen::Vector3f& b : g.bones) b *= factor;
  }
  s.thumb.metacarpal_position *= factor;
  s.thumb.cmc_glide *= factor;
  for (Eigen::Vector3f& b : s.thumb.bones) b *= factor;
  for (float& r : s.radius) r *= factor;
  s.scale *= factor;
  return s;
}

HandSkeleton sample_skeleton(Rng& rng, const SizeVariation& variation) {
  const float size = rng.uniformf(variation.min_scale, variation.max_scale);
  HandSkeleton s = scaled(reference_skeleton(), size);
  const auto jitter = [&] {
    if (variation.proportion_sd <= 0.0f) return 1.0f;
    return 1.0f + rng.truncated_normalf(0.0f, variation.proportion_sd, -variation.proportion_limit,
                                        variation.proportion_limit);
  };
  // The palm: width (x) and length (z) vary independently of the fingers.
  const float palm_width = jitter();
  const float palm_length = jitter();
  const auto palm = [&](Eigen::Vector3f& p) {
    p.x() *= palm_width;
    p.z() *= palm_length;
  };
  for (LongFingerGeometry& g : s.fingers) {
    palm(g.metacarpal_position);
    for (Eigen::Vector3f& b : g.bones) b *= jitter();
  }
  palm(s.thumb.metacarpal_position);
  for (Eigen::Vector3f& b : s.thumb.bones) b *= jitter();
  return s;
}

float finger_length(const HandSkeleton& skeleton, Finger f) {
  if (f == Finger::Thumb) {
    float sum = 0.0f;
    for (const Eigen::Vector3f& b : skeleton.thumb.bones) sum += b.norm();
    return sum;
  }
  const LongFingerGeometry& g = skeleton.finger(f);
  return g.bones[1].norm() + g.bones[2].norm() + g.bones[3].norm();
}

}  // namespace handloco::synth
