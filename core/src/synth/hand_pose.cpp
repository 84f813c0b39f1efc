// Joint limits and blending of hand articulations.

#include "handloco/synth/hand_pose.hpp"

namespace handloco::synth {

namespace {

float lerp(float a, float b, float w) { return a + w * (b - a); }

}  // namespace

HandPose clamped(const HandPose& pose, const JointLimits& limits) {
  HandPose out = pose;
  for (FingerAngles& f : out.fingers) {
    f.mcp_flexion = limits.mcp_flexion.clamp(f.mcp_flexion);
    f.mcp_abduction = limits.mcp_abduction.clamp(f.mcp_abduction);
    f.pip_flexion = limits.pip_flexion.clamp(f.pip_flexion);
    f.dip_flexion = limits.dip_flexion.clamp(f.dip_flexion);
  }
  ThumbAngles& t = out.thumb;
  t.cmc_flexion = limits.cmc_flexion.clamp(t.cmc_flexion);
  t.cmc_abduction = limits.cmc_abduction.clamp(t.cmc_abduction);
  t.cmc_roll = limits.cmc_roll.clamp(t.cmc_roll);
  t.mcp_flexion = limits.thumb_mcp_flexion.clamp(t.mcp_flexion);
  t.ip_flexion = limits.thumb_ip_flexion.clamp(t.ip_flexion);
  return out;
}

bool within_limits(const HandPose& pose, const JointLimits& limits) {
  for (const FingerAngles& f : pose.fingers) {
    if (!limits.mcp_flexion.contains(f.mcp_flexion) || !limits.mcp_abduction.contains(f.mcp_abduction) ||
        !limits.pip_flexion.contains(f.pip_flexion) || !limits.dip_flexion.contains(f.dip_flexion)) {
      return false;
    }
  }
  const ThumbAngles& t = pose.thumb;
  return limits.cmc_flexion.contains(t.cmc_flexion) && limits.cmc_abduction.contains(t.cmc_abduction) &&
         limits.cmc_roll.contains(t.cmc_roll) && limits.thumb_mcp_flexion.contains(t.mcp_flexion) &&
         limits.thumb_ip_flexion.contains(t.ip_flexion);
}

HandPose blend(const HandPose& a, const HandPose& b, float w) {
  HandPose out;
  for (std::size_t i = 0; i < kLongFingerCount; ++i) {
    const FingerAngles& fa = a.fingers[i];
    const FingerAngles& fb = b.fingers[i];
    out.fingers[i] = {lerp(fa.mcp_flexion, fb.mcp_flexion, w), lerp(fa.mcp_abduction, fb.mcp_abduction, w),
                      lerp(fa.pip_flexion, fb.pip_flexion, w), lerp(fa.dip_flexion, fb.dip_flexion, w)};
  }
  const ThumbAngles& ta = a.thumb;
  const ThumbAngles& tb = b.thumb;
  out.thumb = {lerp(ta.cmc_flexion, tb.cmc_flexion, w), lerp(ta.cmc_abduction, tb.cmc_abduction, w),
               lerp(ta.cmc_roll, tb.cmc_roll, w), lerp(ta.mcp_flexion, tb.mcp_flexion, w),
               lerp(ta.ip_flexion, tb.ip_flexion, w)};
  return out;
}

}  // namespace handloco::synth
