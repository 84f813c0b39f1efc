#pragma once
// One hand's joint poses at one instant: what every hand source (OpenXR,
// capture file, synthesizer) produces and the per-frame pipe consumes.

#include <Eigen/Geometry>
#include <array>
#include <cstdint>
#include <limits>
#include <optional>
#include <string_view>

#include "handloco/hand/joint.hpp"

namespace handloco {

enum class Hand : std::uint8_t { Left = 0, Right = 1 };

constexpr std::string_view hand_name(Hand h) { return h == Hand::Left ? "left" : "right"; }

constexpr std::optional<Hand> hand_from_name(std::string_view s) {
  if (s == "left") return Hand::Left;
  if (s == "right") return Hand::Right;
  return std::nullopt;
}

// A tracked joint. Poses are float, as XrPosef is; a field whose valid bit is
// clear carries no information and must not be read.
struct JointPose {
  Eigen::Vector3f position = Eigen::Vector3f::Zero();
  Eigen::Quaternionf orientation = Eigen::Quaternionf::Identity();
  float radius = std::numeric_limits<float>::quiet_NaN();  // NaN: unknown
  std::uint32_t flags = 0;

  bool position_valid() const { return (flags & location_flags::kPositionValid) != 0; }
  bool orientation_valid() const { return (flags & location_flags::kOrientationValid) != 0; }
};

struct HandFrame {
  std::int64_t t_ns = 0;
  Hand hand = Hand::Right;
  bool active = false;
  std::array<JointPose, kJointCount> joints{};

  JointPose& operator[](Joint j) { return joints[index_of(j)]; }
  const JointPose& operator[](Joint j) const { return joints[index_of(j)]; }
};

// A rigid pose in double precision: viewpoints and heads, where error must not
// accumulate over a long session.
struct Pose {
  Eigen::Vector3d position = Eigen::Vector3d::Zero();
  Eigen::Quaterniond orientation = Eigen::Quaterniond::Identity();
};

}  // namespace handloco
