#pragma once
// Joint orientations for hands that have only positions (MediaPipe landmarks,
// a WebXR capture without rotations), in the axes a Quest reports
// (XR_EXT_hand_tracking: each joint's +Z along its bone from the fingertip side
// toward the wrist, +Y out of the back of the hand, +X completing a
// right-handed frame), so that the pose model (paper168) can read them.
//
// How (docs/importers.md, "Orientations from positions"):
//   wrist  -Z toward the middle finger's base, +Y the palm's normal out of the
//          back of the hand, (little_proximal - wrist) x (index_proximal - wrist)
//          for a right hand, made orthogonal to Z;
//   bones  each joint's frame is its parent's, swung (shortest arc) so that its
//          +Z lies along its own bone: carried down the finger joint by joint,
//          which keeps a hinge's flexion axis; what positions cannot tell is
//          the bone's twist about itself;
//   twist  each joint's constant twist relative to that construction comes
//          from the reference hand (reference_hand.hpp, the Quest hand
//          the synthesizer is calibrated on) in its flat pose; the joints a
//          position-only source lacks (palm; index, middle, ring and little
//          metacarpals) are placed where the reference hand has them in the
//          wrist frame above, scaled by the hand's size (wrist to middle base);
//   tips   the distal joint's orientation, as OpenXR reports them.
// `handloco import --derive-orientations` applies it to every imported frame.
// A left hand is converted as its mirror image (features.hpp mirror_x) and
// mirrored back, so left and right stay mirror images.
//
// Flags: every derived orientation (and derived position) is valid; it is
// tracked only when every position it was derived from is tracked.

#include "handloco/hand/hand_frame.hpp"

namespace handloco {

enum class DeriveStatus : std::uint8_t {
  Derived,         // orientations (and missing positions) filled in
  HandInactive,    // nothing to do
  MissingJoints,   // one of the 21 joints a position-only hand has is invalid
  Degenerate,      // two joints coincide or the palm is flat to a line
};

// The 21 joints the conversion reads: wrist, the thumb's metacarpal to tip and
// the other fingers' proximal to tip (MediaPipe's 21 landmarks).
bool derive_orientations_reads(Joint joint);

// Fills in every joint's orientation (and the palm's and the four finger
// metacarpals' positions where they are invalid). Anything but Derived leaves
// the frame as it was. Given positions are never changed.
DeriveStatus derive_orientations(HandFrame& frame);

// A full hand as a position-only source and the converter would deliver it:
// only the 21 joints derive_orientations_reads keep their positions (radii
// too); the palm and the four finger metacarpals lose theirs and every
// orientation is dropped, then derive_orientations fills them in. Why: a pose
// model trained on such synthetic hands learns what the converter makes of a
// hand, not only what a Quest reports (`handloco synth --derive-orientations`).
// Anything but Derived leaves the stripped hand: positions of the 21 joints,
// no orientations, so a pose model cannot read it, as from a real source.
DeriveStatus derive_as_position_only(HandFrame& frame);

}  // namespace handloco
