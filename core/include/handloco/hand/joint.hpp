#pragma once
// Hand joints in XR_EXT_hand_tracking order (XrHandJointEXT 0..25).
// Names match the capture CSV v1 contract (docs/capture-format.md).

#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string_view>

namespace handloco {

enum class Joint : std::uint8_t {
  Palm = 0,
  Wrist,
  ThumbMetacarpal,
  ThumbProximal,
  ThumbDistal,
  ThumbTip,
  IndexMetacarpal,
  IndexProximal,
  IndexIntermediate,
  IndexDistal,
  IndexTip,
  MiddleMetacarpal,
  MiddleProximal,
  MiddleIntermediate,
  MiddleDistal,
  MiddleTip,
  RingMetacarpal,
  RingProximal,
  RingIntermediate,
  RingDistal,
  RingTip,
  LittleMetacarpal,
  LittleProximal,
  LittleIntermediate,
  LittleDistal,
  LittleTip,
};

inline constexpr std::size_t kJointCount = 26;

constexpr std::size_t index_of(Joint j) { return static_cast<std::size_t>(j); }

inline constexpr std::array<std::string_view, kJointCount> kJointNames = {
    "palm",
    "wrist",
    "thumb_metacarpal",
    "thumb_proximal",
    "thumb_distal",
    "thumb_tip",
    "index_metacarpal",
    "index_proximal",
    "index_intermediate",
    "index_distal",
    "index_tip",
    "middle_metacarpal",
    "middle_proximal",
    "middle_intermediate",
    "middle_distal",
    "middle_tip",
    "ring_metacarpal",
    "ring_proximal",
    "ring_intermediate",
    "ring_distal",
    "ring_tip",
    "little_metacarpal",
    "little_proximal",
    "little_intermediate",
    "little_distal",
    "little_tip",
};

constexpr std::string_view joint_name(Joint j) { return kJointNames[index_of(j)]; }

constexpr std::optional<Joint> joint_from_name(std::string_view name) {
  for (std::size_t i = 0; i < kJointCount; ++i) {
    if (kJointNames[i] == name) return static_cast<Joint>(i);
  }
  return std::nullopt;
}

// XrSpaceLocationFlags bits, as the capture format stores them.
namespace location_flags {
inline constexpr std::uint32_t kOrientationValid = 1;
inline constexpr std::uint32_t kPositionValid = 2;
inline constexpr std::uint32_t kOrientationTracked = 4;
inline constexpr std::uint32_t kPositionTracked = 8;
inline constexpr std::uint32_t kAll = 15;
}  // namespace location_flags

}  // namespace handloco
