#pragma once
// Gesture families: samplers of hand articulations, each aiming at one class.
//
// A family draws joint angles around a base pose (for fist, pointing, flat,
// relaxed, horns, shaka and vulcan the real Quest pose's calibrated angles;
// for the others, finger and thumb states built on the same conventions)
// with per-joint spreads inside the anatomical limits (hand_pose.hpp). The
// frame's label is the family's class when the label rule (pose_rule.hpp)
// agrees, otherwise `excluded`: a sample that strays into a class boundary
// band, or across it, is never given a label it might not deserve.
//
// Hard negatives (flagged below) are unknown poses one finger or the thumb
// away from a fist or a pointing hand; the default mix draws them twice as
// often as the other unknown families.

#include <array>
#include <optional>
#include <span>
#include <string_view>
#include <vector>

#include "handloco/synth/hand_pose.hpp"
#include "handloco/synth/pose_rule.hpp"

namespace handloco::synth {

class Rng;

enum class Family : std::uint8_t {
  Fist,
  Pointing,
  Open,
  Flat,
  Relaxed,
  Claw,
  HalfCurl,
  Pinch,
  Ok,
  V,
  Three,
  Four,
  Vulcan,
  Horns,
  Shaka,
  ThumbsUp,
  CallMe,
  L,
  MiddleFinger,
  RingOut,
  LittleOut,
  IndexPlus,
  RandomCurl,
};

struct FamilyInfo {
  Family family;
  std::string_view name;  // as --families takes it
  GestureClass target;
  bool hard_negative;
  std::string_view description;
};

inline constexpr std::array<FamilyInfo, 23> kFamilies = {{
    {Family::Fist, "fist", GestureClass::Fist, false, "all fingers curled; thumb over, beside or tucked in"},
    {Family::Pointing, "pointing", GestureClass::Pointing, false,
     "index extended (straight to slightly bent), others curled; thumb out or tucked"},
    {Family::Open, "open", GestureClass::Unknown, false, "all fingers extended and spread, thumb out"},
    {Family::Flat, "flat", GestureClass::Unknown, false, "all fingers extended together, thumb alongside"},
    {Family::Relaxed, "relaxed", GestureClass::Unknown, false, "fingers and thumb lightly flexed, at rest"},
    {Family::Claw, "claw", GestureClass::Unknown, true, "knuckles straight, middle and end joints bent"},
    {Family::HalfCurl, "half-curl", GestureClass::Unknown, true, "every finger half curled: short of a fist"},
    {Family::Pinch, "pinch", GestureClass::Unknown, true, "thumb and index tips together, others curled or relaxed"},
    {Family::Ok, "ok", GestureClass::Unknown, false, "thumb and index in a ring, others extended"},
    {Family::V, "v", GestureClass::Unknown, true, "index and middle extended, others curled"},
    {Family::Three, "three", GestureClass::Unknown, true, "index, middle and ring extended, little curled"},
    {Family::Four, "four", GestureClass::Unknown, false, "four fingers extended, thumb folded across the palm"},
    {Family::Vulcan, "vulcan", GestureClass::Unknown, false, "fingers extended, split between middle and ring"},
    {Family::Horns, "horns", GestureClass::Unknown, true, "index and little extended, middle and ring curled"},
    {Family::Shaka, "shaka", GestureClass::Unknown, true, "thumb and little extended, others curled"},
    {Family::ThumbsUp, "thumbs-up", GestureClass::Unknown, true, "a fist with the thumb sticking out straight"},
    {Family::CallMe, "call-me", GestureClass::Unknown, true, "thumb and little out, others loosely curled"},
    {Family::L, "l", GestureClass::Unknown, true, "index extended and thumb spread at a right angle"},
    {Family::MiddleFinger, "middle-finger", GestureClass::Unknown, true, "middle extended, others curled"},
    {Family::RingOut, "ring-out", GestureClass::Unknown, true, "ring extended, others curled"},
    {Family::LittleOut, "little-out", GestureClass::Unknown, true, "little finger extended, others curled"},
    {Family::IndexPlus, "index-plus", GestureClass::Unknown, true,
     "index plus one other finger extended (middle, ring or little), others curled"},
    {Family::RandomCurl, "random-curl", GestureClass::Unknown, false, "every joint at a random angle"},
}};

const FamilyInfo& family_info(Family f);
std::optional<Family> family_from_name(std::string_view name);

// A draw of the family's articulation (inside the joint limits).
HandPose sample_pose(Family family, Rng& rng);
// The family's middle-of-the-range pose: sample_pose on Rng::centred(). For
// fist, pointing, flat, relaxed, horns, shaka and vulcan it is the real
// Quest pose (reference_hand.hpp).
HandPose canonical_pose(Family family);

// The label of a pose drawn from `family`: the family's class when the rule
// agrees, otherwise "excluded".
std::string_view family_label(Family family, const HandPose& pose);

// A weighted choice of families.
struct FamilyMix {
  std::vector<Family> families;
  std::vector<double> weights;

  // Classes in equal shares (a third each when all three are present), and
  // within unknown, hard negatives twice as often as the other families.
  static FamilyMix balanced(std::span<const Family> families);
  static FamilyMix all();
  Family draw(Rng& rng) const;
};

// Parses a --families list: family names and the class names "fist",
// "pointing", "unknown" (every unknown family) and "hard-negatives". Throws
// std::invalid_argument naming an unknown entry.
std::vector<Family> parse_families(std::string_view comma_list);

}  // namespace handloco::synth
