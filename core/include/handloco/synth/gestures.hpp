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
  // Issue 13: every static ASL handshape and the everyday poses a hand passes through.
  FistLoose,
  FistThumbUnder,
  PointingD,
  PointingLoose,
  O,
  C,
  U,
  R,
  K,
  X,
  E,
  ThumbTouch,
  HalfOpen,
  Grip,
  Typing,
  Scissors,
  FingerDown,
  KnucklesBent,
  // Issue 30: Monado's hand model points with its other fingers only half folded.
  PointingUneven,
  CurlSweep,
  IndexBent,
};

struct FamilyInfo {
  Family family;
  std::string_view name;  // as --families takes it
  GestureClass target;
  bool hard_negative;
  std::string_view description;
  // In FamilyMix::all(), what `handloco synth` draws unless told: every family
  // but six whose fingers are as flexed as a fist's (e, o, c, x, grip, typing).
  // Trained on, they cost real fists (A, M, S) more than they saved
  // (assets/models/README.md); they are drawn when named, or as hard negatives.
  bool in_default_mix = true;
  // The frame's label is whatever the rule says (fist, pointing or unknown), not
  // only `target` (the class the mixes and sequences file the family under): a
  // family that sweeps the articulations to teach the rule's boundaries everywhere.
  bool labelled_by_rule = false;
};

inline constexpr std::array<FamilyInfo, 44> kFamilies = {{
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
    {Family::FistLoose, "fist-loose", GestureClass::Fist, false,
     "a loose fist: every finger curled just past the rule's threshold; any thumb"},
    {Family::FistThumbUnder, "fist-thumb-under", GestureClass::Fist, false,
     "a fist with the thumb under two or three fingers (ASL M, N, T)"},
    {Family::PointingD, "pointing-d", GestureClass::Pointing, false,
     "index extended, the others resting on the thumb (ASL D)"},
    {Family::PointingLoose, "pointing-loose", GestureClass::Pointing, false,
     "index extended, the others loosely curled"},
    {Family::O, "o", GestureClass::Unknown, true, "fingers curved to meet the thumb in a ring (ASL O, 0)", false},
    {Family::C, "c", GestureClass::Unknown, false, "fingers and thumb curved as around a ball (ASL C)", false},
    {Family::U, "u", GestureClass::Unknown, true, "index and middle extended together (ASL U, H)"},
    {Family::R, "r", GestureClass::Unknown, true, "index and middle extended, pressed across each other (ASL R)"},
    {Family::K, "k", GestureClass::Unknown, true, "index up, middle half out, thumb between (ASL K, P)"},
    {Family::X, "x", GestureClass::Unknown, true, "index hooked, others curled (ASL X)", false},
    {Family::E, "e", GestureClass::Unknown, true, "fingertips bent down onto the thumb, knuckles straight (ASL E)", false},
    {Family::ThumbTouch, "thumb-touch", GestureClass::Unknown, false,
     "the thumb bent toward the middle or ring finger, the others extended (numbers 7, 8)"},
    {Family::HalfOpen, "half-open", GestureClass::Unknown, false, "between relaxed and open"},
    {Family::Grip, "grip", GestureClass::Unknown, true, "holding a handle or a cup: fingers wrapped, thumb opposed", false},
    {Family::Typing, "typing", GestureClass::Unknown, false, "a typing claw: fingers arched, tips down", false},
    {Family::Scissors, "scissors", GestureClass::Unknown, true,
     "index and middle in different non-curled states (walking fingers, scissors), others relaxed or curled"},
    {Family::FingerDown, "finger-down", GestureClass::Unknown, false,
     "an open or flat hand with one finger hanging down"},
    // Drawn only by name (not a member of `hard-negatives` either, so the sets that
    // name that group stay as they were): the position model's training asks for it
    // (scripts/lib/training-sets.sh, assets/models/README.md).
    {Family::KnucklesBent, "knuckles-bent", GestureClass::Unknown, false,
     "the fingers bent at the knuckles, the rest of them straight or nearly (a table-top hand, ASL's bent B)", false},
    // Drawn only by name, so every set drawn before it stays as it was; both models'
    // training asks for it (scripts/lib/training-sets.sh, assets/models/README.md).
    {Family::PointingUneven, "pointing-uneven", GestureClass::Pointing, false,
     "index extended, each other finger folded on its own, tight to barely folded (bent more at the knuckle)", false},
    // Drawn only by name; its frames carry the rule's label, whichever class it is.
    {Family::CurlSweep, "curl-sweep", GestureClass::Unknown, false,
     "a hand driven by one curl a finger (as a hand model or a simulator bends it), any thumb; labelled by the rule",
     false, true},
    // Drawn only by name, labelled by the rule (so in no class's group, and every session's
    // other hand, drawn from the unknown group, stays as it was).
    {Family::IndexBent, "index-bent", GestureClass::Unknown, false,
     "a point whose index is bent at the knuckle past the rule's extended band, straight after it (ASL P through "
     "MediaPipe); labelled by the rule",
     false, true},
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
  // The default mix: every family with in_default_mix, balanced.
  static FamilyMix all();
  Family draw(Rng& rng) const;
};

// Parses a --families list: family names and the class names "fist",
// "pointing", "unknown" (every unknown family; not curl-sweep, whose frames
// may be any class) and "hard-negatives". Throws
// std::invalid_argument naming an unknown entry.
std::vector<Family> parse_families(std::string_view comma_list);

}  // namespace handloco::synth
