#pragma once
// The table of known feature sets: a model file names one, and its input width
// must match. The extraction itself lives in features.hpp.

#include <array>
#include <cstddef>
#include <string_view>

namespace handloco {

struct FeatureSetInfo {
  std::string_view name;
  std::size_t width;
  bool needs_orientations;  // false: usable on position-only sources (MediaPipe)
};

inline constexpr std::array<FeatureSetInfo, 2> kFeatureSets = {{
    // The reference design: 24 Oculus bones x (x, y, z, qx, qy, qz, qw), wrist-relative.
    {"paper168", 168, true},
    // The 21 MediaPipe-layout joints x (x, y, z) in a wrist frame built from
    // positions alone, in units of the hand's size: MediaPipe, WebXR position dumps.
    {"position", 63, false},
}};

constexpr const FeatureSetInfo* find_feature_set(std::string_view name) {
  for (const auto& info : kFeatureSets) {
    if (info.name == name) return &info;
  }
  return nullptr;
}

}  // namespace handloco
