// Gesture families (gestures.hpp): finger and thumb states, the families
// built from them, and family mixes.

#include "handloco/synth/gestures.hpp"

#include <algorithm>
#include <stdexcept>
#include <string>

#include "handloco/synth/kinematics.hpp"
#include "handloco/synth/random.hpp"
#include "handloco/synth/reference_hand.hpp"

namespace handloco::synth {

namespace {

// ------------------------------------------------------------ finger states

// Offsets drawn uniformly around a base finger, degrees. The DIP follows the
// PIP (kDipPerPip) plus a little independent play.
struct FingerSpread {
  float mcp_lo, mcp_hi;
  float pip_lo, pip_hi;
  float abduction = 4.0f;  // +-
  float dip_sd = 4.0f;
};

FingerAngles around(const FingerAngles& base, const FingerSpread& s, Rng& rng) {
  FingerAngles f;
  f.mcp_flexion = base.mcp_flexion + rng.uniformf(s.mcp_lo, s.mcp_hi);
  f.mcp_abduction = base.mcp_abduction + rng.uniformf(-s.abduction, s.abduction);
  f.pip_flexion = base.pip_flexion + rng.uniformf(s.pip_lo, s.pip_hi);
  f.dip_flexion = base.dip_flexion + kDipPerPip * (f.pip_flexion - base.pip_flexion) +
                  static_cast<float>(rng.normal(0.0, s.dip_sd));
  return f;
}

const FingerAngles& real(QuestPose p, Finger f) { return quest_pose_angles(p).finger(f); }

// A finger held at set flexion angles (MCP, PIP, DIP), with a share of a real
// pose's abduction, drawn around them: the shape most finger states share.
FingerAngles held(Finger f, float mcp, float pip, float dip, QuestPose abduction_of, float abduction_share,
                  const FingerSpread& spread, Rng& rng) {
  return around({mcp, real(abduction_of, f).mcp_abduction * abduction_share, pip, dip}, spread, rng);
}

// How tightly a curled finger closes. People's fists are more often looser
// than the one Quest recording than tighter: Tight is centred on the real
// pose, Looser opens toward the rule's "curled" threshold, Loose (5 %)
// reaches into the boundary band: those draws are excluded, and keep the
// rule's exclusion exercised.
enum class Curl { Tight, Looser, Loose };

Curl draw_curl(Rng& rng) {
  const std::array<double, 3> w = {0.62, 0.33, 0.05};
  return static_cast<Curl>(rng.weighted(w));
}

// Curled around a real pose's curled finger (the fist's, or the pointing
// hand's middle, ring and little).
FingerAngles curled_like(const FingerAngles& base, Curl curl, Rng& rng) {
  switch (curl) {
    case Curl::Tight: return around(base, {-11.0f, 11.0f, -9.0f, 9.0f}, rng);
    case Curl::Looser: {
      // Down to just past the rule's thresholds (MCP 45, PIP 70), not beyond.
      const float mcp_lo = std::min(0.0f, std::max(-22.0f, kPoseRule.curled_mcp + 1.0f - base.mcp_flexion));
      const float pip_lo = std::min(0.0f, std::max(-25.0f, kPoseRule.curled_pip + 2.0f - base.pip_flexion));
      return around(base, {mcp_lo, 0.0f, pip_lo, 0.0f}, rng);
    }
    case Curl::Loose: break;
  }
  return around(base, {-30.0f, 5.0f, -40.0f, 0.0f}, rng);
}

FingerAngles curled(Finger f, Rng& rng, Curl curl = Curl::Tight) {
  return curled_like(quest_pose_angles(QuestPose::Fist).finger(f), curl, rng);
}
// Extended: from slightly hyperextended to slightly bent.
FingerAngles extended(Finger f, Rng& rng) {
  FingerAngles base = real(QuestPose::Flat, f);
  base.pip_flexion += 8.0f;
  base.dip_flexion += kDipPerPip * 8.0f;
  return around(base, {-18.0f, 20.0f, -10.0f, 12.0f}, rng);
}
// Extended but possibly well bent: reaches into the boundary band.
FingerAngles extended_loosely(Finger f, Rng& rng) {
  return around(real(QuestPose::Flat, f), {-10.0f, 40.0f, 0.0f, 45.0f}, rng);
}
FingerAngles relaxed(Finger f, Rng& rng) { return around(real(QuestPose::Relax, f), {-12.0f, 12.0f, -12.0f, 12.0f}, rng); }
FingerAngles half_curled(Finger f, Rng& rng) {
  return held(f, 32.0f, 42.0f, 28.0f, QuestPose::Fist, 0.5f, {-12.0f, 12.0f, -12.0f, 10.0f}, rng);
}
FingerAngles clawed(Finger f, Rng& rng) {
  return held(f, 0.0f, 85.0f, 57.0f, QuestPose::Flat, 1.0f, {-10.0f, 18.0f, -22.0f, 20.0f}, rng);
}
FingerAngles loosely_curled(Finger f, Rng& rng) {
  return held(f, 50.0f, 75.0f, 50.0f, QuestPose::Fist, 1.0f, {-12.0f, 15.0f, -15.0f, 15.0f}, rng);
}
// Resting on the thumb's tip or pad (ASL D, O): knuckle and middle joint half bent.
FingerAngles resting_on_thumb(Finger f, Rng& rng) {
  return held(f, 40.0f, 56.0f, 37.0f, QuestPose::Fist, 0.5f, {-8.0f, 10.0f, -10.0f, 12.0f}, rng);
}
// Curved as in an O: the knuckle a little, the middle joint well bent.
FingerAngles ring_curved(Finger f, Rng& rng) {
  return held(f, 22.0f, 64.0f, 42.0f, QuestPose::Fist, 0.5f, {-7.0f, 7.0f, -10.0f, 12.0f}, rng);
}
FingerAngles ball_curved(Finger f, Rng& rng) {
  return held(f, 15.0f, 40.0f, 28.0f, QuestPose::Flat, 1.0f, {-8.0f, 8.0f, -10.0f, 10.0f}, rng);
}
FingerAngles hooked(Finger f, Rng& rng) {
  return held(f, 12.0f, 92.0f, 58.0f, QuestPose::Flat, 1.0f, {-10.0f, 10.0f, -10.0f, 10.0f}, rng);
}
FingerAngles tips_down(Finger f, Rng& rng) {
  return held(f, 18.0f, 98.0f, 62.0f, QuestPose::Fist, 0.5f, {-10.0f, 8.0f, -10.0f, 8.0f}, rng);
}
// Around a cup or a thick handle, 5-8 cm across (a thin handle is a fist, and
// the rule says so: docs/synthesizer.md).
FingerAngles wrapped(Finger f, Rng& rng) {
  return held(f, 24.0f, 60.0f, 40.0f, QuestPose::Fist, 0.6f, {-8.0f, 6.0f, -8.0f, 10.0f}, rng);
}
FingerAngles arched(Finger f, Rng& rng) {  // typing: the middle joints well bent
  return held(f, 22.0f, 58.0f, 36.0f, QuestPose::Flat, 1.0f, {-8.0f, 8.0f, -6.0f, 10.0f}, rng);
}
FingerAngles half_open(Finger f, Rng& rng) {
  return held(f, 12.0f, 20.0f, 12.0f, QuestPose::Flat, 1.0f, {-8.0f, 8.0f, -10.0f, 10.0f}, rng);
}
// One of scissors' or walking fingers: bent at the knuckle, the rest of it
// straight (so not folded: pose_rule.hpp).
FingerAngles knuckle_bent(Finger f, Rng& rng) {
  return held(f, 35.0f, 8.0f, 5.0f, QuestPose::Flat, 1.0f, {-15.0f, 15.0f, -8.0f, 8.0f}, rng);
}
FingerAngles hanging(Finger f, Rng& rng) {
  return held(f, 62.0f, 35.0f, 22.0f, QuestPose::Flat, 1.0f, {-15.0f, 15.0f, -15.0f, 20.0f}, rng);
}
// Barely folded: bent more at the knuckle than at the middle joint, down to the
// bottom of the rule's "folded" band (MCP + PIP 80, PIP 40): how a hand whose
// fingers are driven by one curl each (Monado's) folds them half way.
FingerAngles half_folded(Finger f, Rng& rng) {
  return held(f, 50.0f, 46.0f, 24.0f, QuestPose::Fist, 0.5f, {-15.0f, 20.0f, -8.0f, 14.0f, 4.0f, 8.0f}, rng);
}
// Folded as far as the knuckle goes (its limit, 95), the middle joint well bent
// and the end joint less than the real hand's 2/3 of it: a hand model's full curl.
FingerAngles folded_deep(Finger f, Rng& rng) {
  return held(f, 87.0f, 84.0f, 42.0f, QuestPose::Fist, 1.0f, {-10.0f, 8.0f, -12.0f, 14.0f, 4.0f, 8.0f}, rng);
}
// A pointing hand's index, around the real point's.
FingerAngles pointing_index(Rng& rng) {
  return around(quest_pose_angles(QuestPose::Point).finger(Finger::Index), {-15, 15, -10, 14}, rng);
}
FingerAngles random_finger(Rng& rng) {
  FingerAngles f;
  f.mcp_flexion = rng.uniformf(-15.0f, 90.0f);
  f.mcp_abduction = rng.uniformf(-12.0f, 12.0f);
  f.pip_flexion = rng.uniformf(0.0f, 105.0f);
  f.dip_flexion = kDipPerPip * f.pip_flexion + static_cast<float>(rng.normal(0.0, 8.0));
  return f;
}

// Spreads the fingers apart: the index radially, ring and little ulnarly.
void spread(HandPose& p, float degrees) {
  constexpr std::array<float, kLongFingerCount> share = {1.0f, 0.2f, -0.6f, -1.2f};
  for (std::size_t i = 0; i < kLongFingerCount; ++i) p.fingers[i].mcp_abduction += share[i] * degrees;
}

// ------------------------------------------------------------- thumb states

struct ThumbSpread {
  float cmc_flexion, cmc_abduction, cmc_roll, mcp, ip;  // +- each
};

ThumbAngles around(const ThumbAngles& base, const ThumbSpread& s, Rng& rng) {
  return {base.cmc_flexion + rng.uniformf(-s.cmc_flexion, s.cmc_flexion),
          base.cmc_abduction + rng.uniformf(-s.cmc_abduction, s.cmc_abduction),
          base.cmc_roll + rng.uniformf(-s.cmc_roll, s.cmc_roll), base.mcp_flexion + rng.uniformf(-s.mcp, s.mcp),
          base.ip_flexion + rng.uniformf(-s.ip, s.ip)};
}

constexpr ThumbSpread kThumbPlay{7.0f, 6.0f, 2.0f, 10.0f, 10.0f};

// The bases were placed by forward kinematics on the reference hand (see
// docs/synthesizer.md): e.g. "beside" rests the thumb's pad on the side of
// the index's middle phalanx; "up" and "l" point the thumb within about 35
// and 20 degrees of the radial axis.
ThumbAngles thumb_over(Rng& rng) { return around(quest_pose_angles(QuestPose::Fist).thumb, {8, 5, 2, 10, 12}, rng); }
ThumbAngles thumb_beside(Rng& rng) { return around({22.0f, 5.0f, 0.0f, 10.0f, 15.0f}, {6, 5, 2, 10, 10}, rng); }
ThumbAngles thumb_tucked_in(Rng& rng) { return around({62.0f, -10.0f, 0.0f, 35.0f, 45.0f}, {5, 5, 2, 10, 10}, rng); }
ThumbAngles thumb_out(Rng& rng) { return around(quest_pose_angles(QuestPose::Point).thumb, {8, 8, 2, 10, 10}, rng); }
ThumbAngles thumb_over_fingers(Rng& rng) { return around({50.0f, 0.0f, 0.0f, 10.0f, 45.0f}, {6, 6, 2, 10, 12}, rng); }
// Resting on the curled middle finger (as in the ASL letter D).
ThumbAngles thumb_on_middle(Rng& rng) { return around({45.0f, 8.0f, 0.0f, 5.0f, 20.0f}, {6, 6, 2, 8, 10}, rng); }
ThumbAngles thumb_flat(Rng& rng) { return around(quest_pose_angles(QuestPose::Flat).thumb, {8, 6, 2, 8, 10}, rng); }
ThumbAngles thumb_relaxed(Rng& rng) { return around(quest_pose_angles(QuestPose::Relax).thumb, kThumbPlay, rng); }
ThumbAngles thumb_spread(Rng& rng) { return around({-5.0f, 35.0f, 0.0f, -15.0f, -5.0f}, {6, 10, 2, 8, 8}, rng); }
ThumbAngles thumb_up(Rng& rng) { return around({-8.0f, 44.0f, 0.0f, -15.0f, -5.0f}, {6, 11, 2, 8, 8}, rng); }
ThumbAngles thumb_l(Rng& rng) { return around({-7.0f, 56.0f, 0.0f, -10.0f, -3.0f}, {4, 4, 2, 5, 5}, rng); }
ThumbAngles thumb_folded(Rng& rng) { return around({58.0f, -5.0f, 0.0f, 30.0f, 35.0f}, {5, 5, 2, 10, 10}, rng); }
// Under two or three curled fingers, its tip between them (ASL M, N, T).
ThumbAngles thumb_under(Rng& rng) { return around({56.0f, -6.0f, 0.0f, 22.0f, 18.0f}, {6, 5, 2, 8, 10}, rng); }
// Opposed to the fingers, as around a ball, a cup or in an O.
ThumbAngles thumb_opposed(Rng& rng) { return around({32.0f, 28.0f, 4.0f, 12.0f, 18.0f}, {8, 8, 2, 10, 12}, rng); }
// Between index and middle (ASL K).
ThumbAngles thumb_between(Rng& rng) { return around({28.0f, 18.0f, 0.0f, 5.0f, 5.0f}, {6, 6, 2, 8, 8}, rng); }
ThumbAngles thumb_random(Rng& rng) {
  const JointLimits& l = kJointLimits;
  return {rng.uniformf(l.cmc_flexion.min, l.cmc_flexion.max), rng.uniformf(l.cmc_abduction.min, l.cmc_abduction.max),
          rng.uniformf(-5.0f, 5.0f), rng.uniformf(-30.0f, 50.0f), rng.uniformf(-10.0f, 70.0f)};
}

// ------------------------------------------------------------------ helpers

using FingerState = FingerAngles (*)(Finger, Rng&);

FingerAngles curled_tight(Finger f, Rng& rng) { return curled(f, rng); }

HandPose with_fingers(FingerState index, FingerState middle, FingerState ring, FingerState little, Rng& rng) {
  HandPose p;
  p.finger(Finger::Index) = index(Finger::Index, rng);
  p.finger(Finger::Middle) = middle(Finger::Middle, rng);
  p.finger(Finger::Ring) = ring(Finger::Ring, rng);
  p.finger(Finger::Little) = little(Finger::Little, rng);
  return p;
}

// Around a real pose: each finger and the thumb jittered in place.
HandPose around_real(QuestPose pose, Rng& rng) {
  const HandPose& base = quest_pose_angles(pose);
  HandPose p;
  for (Finger f : kLongFingers) p.finger(f) = around(base.finger(f), {-8.0f, 8.0f, -8.0f, 8.0f}, rng);
  p.thumb = around(base.thumb, kThumbPlay, rng);
  return p;
}

float tip_gap(const HandPose& p) {
  const HandJoints j = pose_right_hand(reference_skeleton(), p);
  return (j[index_of(Joint::ThumbTip)].position - j[index_of(Joint::IndexTip)].position).norm();
}

// Index and thumb in a pinch: drawn until the tips are within 2 cm (centre
// to centre on the reference hand; the pads touch near 1.2 cm).
void pinch(HandPose& p, Rng& rng) {
  for (int attempt = 0; attempt < 64; ++attempt) {
    FingerAngles& index = p.finger(Finger::Index);
    // MCP from 50 and PIP up to 50: the index is then clearly neither curled
    // nor extended (pose_rule.hpp), so a pinch with the other fingers curled
    // is a clean hard negative, not an ambiguous fist or pointing hand.
    index.mcp_flexion = rng.uniformf(50.0f, 62.0f);
    index.mcp_abduction = rng.uniformf(0.0f, 10.0f);
    index.pip_flexion = rng.uniformf(34.0f, 50.0f);
    index.dip_flexion = kDipPerPip * index.pip_flexion + rng.uniformf(-5.0f, 5.0f);
    p.thumb = {rng.uniformf(40.0f, 56.0f), rng.uniformf(-8.0f, 12.0f), rng.uniformf(-2.0f, 2.0f),
               rng.uniformf(-5.0f, 10.0f), rng.uniformf(-5.0f, 15.0f)};
    if (tip_gap(p) < 0.02f || rng.is_centred()) return;
  }
}

// --------------------------------------------------------------- families

HandPose draw(Family family, Rng& rng) {
  HandPose p;
  switch (family) {
    case Family::Fist: {
      const Curl curl = draw_curl(rng);
      for (Finger f : kLongFingers) p.finger(f) = curled(f, rng, curl);
      const std::array<double, 3> w = {0.45, 0.35, 0.20};
      switch (rng.weighted(w)) {
        case 0: p.thumb = thumb_over(rng); break;
        case 1: p.thumb = thumb_beside(rng); break;
        default: p.thumb = thumb_tucked_in(rng); break;
      }
      break;
    }
    case Family::Pointing: {
      const HandPose& real_point = quest_pose_angles(QuestPose::Point);
      p.finger(Finger::Index) = rng.chance(0.06) ? extended_loosely(Finger::Index, rng)
                                                : around(real_point.finger(Finger::Index), {-20, 20, -14, 14}, rng);
      const Curl curl = draw_curl(rng);
      for (Finger f : {Finger::Middle, Finger::Ring, Finger::Little}) p.finger(f) = curled_like(real_point.finger(f), curl, rng);
      const std::array<double, 3> w = {0.4, 0.35, 0.25};
      switch (rng.weighted(w)) {
        case 0: p.thumb = thumb_out(rng); break;
        case 1: p.thumb = thumb_over_fingers(rng); break;
        default: p.thumb = thumb_on_middle(rng); break;
      }
      break;
    }
    case Family::Open:
      p = with_fingers(extended, extended, extended, extended, rng);
      spread(p, rng.uniformf(8.0f, 20.0f));
      p.thumb = thumb_spread(rng);
      break;
    case Family::Flat:
      p = around_real(QuestPose::Flat, rng);
      spread(p, rng.uniformf(-3.5f, 3.5f));
      p.thumb = thumb_flat(rng);
      break;
    case Family::Relaxed:
      p = with_fingers(relaxed, relaxed, relaxed, relaxed, rng);
      p.thumb = thumb_relaxed(rng);
      break;
    case Family::Claw:
      p = with_fingers(clawed, clawed, clawed, clawed, rng);
      p.thumb = around({20.0f, 15.0f, 0.0f, 20.0f, 40.0f}, kThumbPlay, rng);
      break;
    case Family::HalfCurl:
      // On the boundary since pointing takes folded fingers (docs/synthesizer.md):
      // an index half out beside half-curled fingers is `excluded` in two draws of three.
      p = with_fingers(half_curled, half_curled, half_curled, half_curled, rng);
      p.thumb = rng.chance(0.5) ? thumb_relaxed(rng) : thumb_beside(rng);
      break;
    case Family::Pinch: {
      const std::array<double, 3> w = {0.4, 0.3, 0.3};
      const std::size_t others = rng.weighted(w);
      const FingerState state = others == 0 ? curled_tight : (others == 1 ? relaxed : half_curled);
      p = with_fingers(state, state, state, state, rng);
      pinch(p, rng);
      break;
    }
    case Family::Ok:
      p = with_fingers(extended, extended, extended, extended, rng);
      spread(p, rng.uniformf(5.0f, 18.0f));
      pinch(p, rng);
      break;
    case Family::V: {
      p = with_fingers(extended, extended, curled_tight, curled_tight, rng);
      const float apart = rng.uniformf(4.0f, 16.0f);
      p.finger(Finger::Index).mcp_abduction += apart;
      p.finger(Finger::Middle).mcp_abduction -= 0.5f * apart;
      p.thumb = rng.chance(0.6) ? thumb_over_fingers(rng) : thumb_out(rng);
      break;
    }
    case Family::Three:
      p = with_fingers(extended, extended, extended, curled_tight, rng);
      spread(p, rng.uniformf(0.0f, 12.0f));
      p.thumb = rng.chance(0.6) ? thumb_folded(rng) : thumb_out(rng);
      break;
    case Family::Four:
      p = with_fingers(extended, extended, extended, extended, rng);
      spread(p, rng.uniformf(0.0f, 14.0f));
      p.thumb = thumb_folded(rng);
      break;
    case Family::Vulcan:
      p = around_real(QuestPose::Vulcan, rng);
      break;
    case Family::Horns:
      p = around_real(QuestPose::Horns, rng);
      if (rng.chance(0.3)) p.thumb = thumb_out(rng);
      break;
    case Family::Shaka:
      p = around_real(QuestPose::Shaka, rng);
      if (rng.chance(0.3)) p.thumb = thumb_spread(rng);
      break;
    case Family::ThumbsUp:
      for (Finger f : kLongFingers) p.finger(f) = curled(f, rng);
      p.thumb = thumb_up(rng);
      break;
    case Family::CallMe:
      p = with_fingers(loosely_curled, loosely_curled, loosely_curled, extended, rng);
      p.finger(Finger::Little).mcp_abduction -= rng.uniformf(5.0f, 15.0f);
      p.thumb = rng.chance(0.5) ? thumb_spread(rng) : thumb_up(rng);
      break;
    case Family::L:
      p = with_fingers(extended, curled_tight, curled_tight, curled_tight, rng);
      p.thumb = thumb_l(rng);
      break;
    case Family::MiddleFinger:
      p = with_fingers(curled_tight, extended, curled_tight, curled_tight, rng);
      p.thumb = rng.chance(0.5) ? thumb_over(rng) : thumb_beside(rng);
      break;
    case Family::RingOut:
      // The ring finger does not straighten alone: its neighbours follow a little.
      p = with_fingers(curled_tight, loosely_curled, extended, loosely_curled, rng);
      p.thumb = thumb_over(rng);
      break;
    case Family::LittleOut:
      p = with_fingers(curled_tight, curled_tight, curled_tight, extended, rng);
      p.thumb = rng.chance(0.5) ? thumb_over(rng) : thumb_beside(rng);
      break;
    case Family::IndexPlus: {
      p = with_fingers(extended, curled_tight, curled_tight, curled_tight, rng);
      const std::array<double, 3> w = {0.4, 0.3, 0.3};
      const Finger other = std::array{Finger::Middle, Finger::Ring, Finger::Little}[rng.weighted(w)];
      // Straight to well bent: the bent end is the boundary the model must learn.
      // (Bent further, a finger is "folded", and folded fingers beside an
      // extended index make a pointing hand: the rule's band starts there.)
      p.finger(other) = around(real(QuestPose::Flat, other), {-10.0f, 24.0f, 0.0f, 26.0f}, rng);
      p.thumb = rng.chance(0.5) ? thumb_out(rng) : thumb_over_fingers(rng);
      break;
    }
    case Family::RandomCurl:
      for (Finger f : kLongFingers) p.finger(f) = random_finger(rng);
      p.thumb = thumb_random(rng);
      break;
    case Family::FistLoose: {
      for (Finger f : kLongFingers) p.finger(f) = curled(f, rng, Curl::Looser);
      const std::array<double, 4> w = {0.3, 0.3, 0.2, 0.2};
      switch (rng.weighted(w)) {
        case 0: p.thumb = thumb_over(rng); break;
        case 1: p.thumb = thumb_beside(rng); break;
        case 2: p.thumb = thumb_under(rng); break;
        default: p.thumb = thumb_tucked_in(rng); break;
      }
      break;
    }
    case Family::FistThumbUnder:
      for (Finger f : kLongFingers) p.finger(f) = curled(f, rng, rng.chance(0.5) ? Curl::Tight : Curl::Looser);
      p.thumb = thumb_under(rng);
      break;
    case Family::PointingD: {
      p.finger(Finger::Index) = pointing_index(rng);
      for (Finger f : {Finger::Middle, Finger::Ring, Finger::Little}) p.finger(f) = resting_on_thumb(f, rng);
      p.thumb = thumb_on_middle(rng);
      break;
    }
    case Family::PointingLoose: {
      p.finger(Finger::Index) = pointing_index(rng);
      for (Finger f : {Finger::Middle, Finger::Ring, Finger::Little}) p.finger(f) = loosely_curled(f, rng);
      p.thumb = rng.chance(0.5) ? thumb_out(rng) : thumb_over_fingers(rng);
      break;
    }
    case Family::O:
      p = with_fingers(ring_curved, ring_curved, ring_curved, ring_curved, rng);
      p.thumb = thumb_opposed(rng);
      break;
    case Family::C:
      p = with_fingers(ball_curved, ball_curved, ball_curved, ball_curved, rng);
      p.thumb = thumb_opposed(rng);
      p.thumb.cmc_abduction += 8.0f;  // the C's gap
      break;
    case Family::U:
    case Family::R: {
      p = with_fingers(extended, extended, curled_tight, curled_tight, rng);
      // Together (U, H); or pressed across each other (R): the kinematics has no
      // contact, so R is the two drawn toward and slightly past each other.
      const float toward = family == Family::U ? rng.uniformf(-1.0f, 3.0f) : rng.uniformf(4.0f, 9.0f);
      p.finger(Finger::Index).mcp_abduction = real(QuestPose::Flat, Finger::Index).mcp_abduction - toward;
      p.finger(Finger::Middle).mcp_abduction = real(QuestPose::Flat, Finger::Middle).mcp_abduction + 0.5f * toward;
      p.thumb = rng.chance(0.6) ? thumb_over_fingers(rng) : thumb_over(rng);
      break;
    }
    case Family::K: {
      p = with_fingers(extended, curled_tight, curled_tight, curled_tight, rng);
      p.finger(Finger::Middle) = around(FingerAngles{45.0f, 0.0f, 6.0f, 4.0f}, FingerSpread{-12.0f, 12.0f, -6.0f, 12.0f}, rng);
      p.finger(Finger::Index).mcp_abduction += rng.uniformf(4.0f, 12.0f);
      p.thumb = thumb_between(rng);
      break;
    }
    case Family::X:
      p = with_fingers(hooked, curled_tight, curled_tight, curled_tight, rng);
      p.thumb = rng.chance(0.5) ? thumb_over_fingers(rng) : thumb_over(rng);
      break;
    case Family::E:
      p = with_fingers(tips_down, tips_down, tips_down, tips_down, rng);
      p.thumb = thumb_folded(rng);
      break;
    case Family::ThumbTouch: {
      p = with_fingers(extended, extended, extended, extended, rng);
      spread(p, rng.uniformf(2.0f, 12.0f));
      const Finger bent = rng.chance(0.5) ? Finger::Middle : Finger::Ring;
      p.finger(bent) = around(FingerAngles{48.0f, real(QuestPose::Flat, bent).mcp_abduction, 42.0f, 28.0f},
                              FingerSpread{-10.0f, 10.0f, -12.0f, 12.0f}, rng);
      p.thumb = thumb_opposed(rng);
      break;
    }
    case Family::HalfOpen:
      p = with_fingers(half_open, half_open, half_open, half_open, rng);
      spread(p, rng.uniformf(0.0f, 10.0f));
      p.thumb = rng.chance(0.5) ? thumb_relaxed(rng) : thumb_spread(rng);
      break;
    case Family::Grip:
      p = with_fingers(wrapped, wrapped, wrapped, wrapped, rng);
      p.thumb = rng.chance(0.7) ? thumb_opposed(rng) : thumb_beside(rng);
      break;
    case Family::Typing:
      p = with_fingers(arched, arched, arched, arched, rng);
      spread(p, rng.uniformf(0.0f, 8.0f));
      p.thumb = thumb_relaxed(rng);
      break;
    case Family::Scissors: {
      const FingerState others = rng.chance(0.5) ? relaxed : curled_tight;
      p = with_fingers(extended, knuckle_bent, others, others, rng);
      if (rng.chance(0.5)) {  // the other way round: the flexions trade places, each keeps its spread
        FingerAngles& a = p.finger(Finger::Index);
        FingerAngles& b = p.finger(Finger::Middle);
        std::swap(a.mcp_flexion, b.mcp_flexion);
        std::swap(a.pip_flexion, b.pip_flexion);
        std::swap(a.dip_flexion, b.dip_flexion);
      }
      p.thumb = rng.chance(0.5) ? thumb_relaxed(rng) : thumb_over_fingers(rng);
      break;
    }
    case Family::FingerDown: {
      p = rng.chance(0.5) ? with_fingers(extended, extended, extended, extended, rng) : around_real(QuestPose::Flat, rng);
      const Finger down = std::array{Finger::Index, Finger::Middle, Finger::Ring, Finger::Little}[rng.index(4)];
      p.finger(down) = hanging(down, rng);
      p.thumb = rng.chance(0.5) ? thumb_flat(rng) : thumb_spread(rng);
      break;
    }
    case Family::PointingUneven: {
      // The pointing and pointing-loose families fold the three fingers alike and
      // well; people leave them unevenly and loosely folded, and a hand model driven
      // by one curl a finger (Monado's) folds each anywhere from barely to past the
      // real fist's knuckles. Each finger on its own draw of five folds; three hands
      // in ten fold all three the same way.
      const HandPose& real_point = quest_pose_angles(QuestPose::Point);
      // The index anywhere the rule calls extended: from dead straight (a hand
      // model's zero) to just short of 30 degrees at the knuckle and the middle joint.
      p.finger(Finger::Index) = around(real_point.finger(Finger::Index), {-15, 33, -14, 19}, rng);
      const std::array<double, 5> fold_w = {0.2, 0.15, 0.15, 0.3, 0.2};
      const std::optional<std::size_t> shared_fold =
          rng.chance(0.3) ? std::optional<std::size_t>(rng.weighted(fold_w)) : std::nullopt;
      for (Finger f : {Finger::Middle, Finger::Ring, Finger::Little}) {
        switch (shared_fold.value_or(rng.weighted(fold_w))) {
          case 0: p.finger(f) = curled_like(real_point.finger(f), Curl::Tight, rng); break;
          case 1: p.finger(f) = curled_like(real_point.finger(f), Curl::Looser, rng); break;
          case 2: p.finger(f) = loosely_curled(f, rng); break;
          case 3: p.finger(f) = half_folded(f, rng); break;
          default: p.finger(f) = folded_deep(f, rng); break;
        }
      }
      // Any thumb the rule lets a point have (not an L): the rule drops the rest.
      const std::array<double, 4> thumb_w = {0.3, 0.25, 0.2, 0.25};
      switch (rng.weighted(thumb_w)) {
        case 0: p.thumb = thumb_out(rng); break;
        case 1: p.thumb = thumb_over_fingers(rng); break;
        case 2: p.thumb = thumb_on_middle(rng); break;
        default: p.thumb = thumb_random(rng); break;
      }
      break;
    }
    case Family::CurlSweep: {
      // One curl c in [0, 1] a finger bends its three joints together, toward a
      // full curl whose angles this hand draws (a hand model's own proportions:
      // Monado's bends the knuckle furthest, people the middle joint). A third of
      // the hands are drawn point-like (the index barely curled, the others past
      // a third), a third fist-like (every finger past half), a third anywhere,
      // so that both motions' boundaries are crossed as often as unknown's.
      const float full_mcp = rng.uniformf(60.0f, 100.0f), full_pip = rng.uniformf(60.0f, 110.0f);
      const float full_dip = rng.uniformf(20.0f, 85.0f);
      const std::size_t shape = rng.index(3);
      for (Finger f : kLongFingers) {
        float c = rng.uniformf(0.0f, 1.0f);
        if (shape == 0) c = f == Finger::Index ? rng.uniformf(0.0f, 0.4f) : rng.uniformf(0.35f, 1.0f);
        if (shape == 1) c = rng.uniformf(0.5f, 1.0f);
        FingerAngles& a = p.finger(f);
        a.mcp_flexion = c * full_mcp + rng.uniformf(-4.0f, 4.0f);
        a.mcp_abduction = (1.0f - c) * rng.uniformf(-8.0f, 8.0f);
        a.pip_flexion = c * full_pip + rng.uniformf(-4.0f, 4.0f);
        a.dip_flexion = c * full_dip + rng.uniformf(-4.0f, 4.0f);
      }
      const std::array<double, 7> thumb_w = {0.3, 0.1, 0.1, 0.15, 0.15, 0.1, 0.1};
      switch (rng.weighted(thumb_w)) {
        case 0: p.thumb = thumb_random(rng); break;
        case 1: p.thumb = thumb_over(rng); break;
        case 2: p.thumb = thumb_beside(rng); break;
        case 3: p.thumb = thumb_out(rng); break;
        case 4: p.thumb = thumb_over_fingers(rng); break;
        case 5: p.thumb = thumb_up(rng); break;
        default: p.thumb = thumb_spread(rng); break;
      }
      break;
    }
    case Family::IndexBent: {
      // A point's hand with the index bent at the knuckle 50-80 degrees (where the rule's
      // "extended" says no) and nearly straight after it: no point to the rule, yet a
      // hand that is a point in every other finger. The real ASL P through MediaPipe
      // reads so (its middle finger, half out, often tracked as folded): the retrained
      // candidates read those frames as points (assets/models/README.md).
      p.finger(Finger::Index) = held(Finger::Index, 65.0f, 10.0f, 6.0f, QuestPose::Flat, 1.0f,
                                     {-15.0f, 15.0f, -10.0f, 15.0f}, rng);
      const HandPose& real_point = quest_pose_angles(QuestPose::Point);
      const std::array<double, 3> fold_w = {0.4, 0.3, 0.3};
      for (Finger f : {Finger::Middle, Finger::Ring, Finger::Little}) {
        switch (rng.weighted(fold_w)) {
          case 0: p.finger(f) = curled_like(real_point.finger(f), Curl::Tight, rng); break;
          case 1: p.finger(f) = loosely_curled(f, rng); break;
          default: p.finger(f) = half_folded(f, rng); break;
        }
      }
      const std::array<double, 3> thumb_w = {0.4, 0.3, 0.3};
      switch (rng.weighted(thumb_w)) {
        case 0: p.thumb = thumb_out(rng); break;
        case 1: p.thumb = thumb_over_fingers(rng); break;
        default: p.thumb = thumb_on_middle(rng); break;
      }
      break;
    }
    case Family::KnucklesBent: {
      const float knuckle = rng.uniformf(55.0f, 95.0f);
      for (Finger f : kLongFingers) {
        FingerAngles& a = p.finger(f);
        a.mcp_flexion = knuckle + rng.uniformf(-8.0f, 8.0f);
        a.mcp_abduction = rng.uniformf(-5.0f, 5.0f);
        a.pip_flexion = rng.uniformf(0.0f, 40.0f);
        a.dip_flexion = kDipPerPip * a.pip_flexion + static_cast<float>(rng.normal(0.0, 5.0));
      }
      p.thumb = rng.chance(0.5) ? thumb_flat(rng) : thumb_relaxed(rng);
      break;
    }
  }
  return clamped(p);
}

}  // namespace

const FamilyInfo& family_info(Family f) { return kFamilies[static_cast<std::size_t>(f)]; }

std::optional<Family> family_from_name(std::string_view name) {
  for (const FamilyInfo& info : kFamilies) {
    if (info.name == name) return info.family;
  }
  return std::nullopt;
}

HandPose sample_pose(Family family, Rng& rng) { return draw(family, rng); }

HandPose canonical_pose(Family family) {
  Rng centre = Rng::centred();
  return draw(family, centre);
}

std::string_view family_label(Family family, const HandPose& pose) {
  const auto c = classify(pose);
  const FamilyInfo& info = family_info(family);
  return c && (info.labelled_by_rule || *c == info.target) ? class_label(*c) : kExcludedLabel;
}

FamilyMix FamilyMix::balanced(std::span<const Family> families) {
  FamilyMix mix;
  std::array<double, 3> class_weight{};  // sum of family weights per class
  const auto own = [](Family f) { return family_info(f).hard_negative ? 2.0 : 1.0; };
  for (Family f : families) class_weight[static_cast<std::size_t>(family_info(f).target)] += own(f);
  for (Family f : families) {
    mix.families.push_back(f);
    mix.weights.push_back(own(f) / class_weight[static_cast<std::size_t>(family_info(f).target)]);
  }
  return mix;
}

FamilyMix FamilyMix::all() {
  std::vector<Family> every;
  for (const FamilyInfo& info : kFamilies) {
    if (info.in_default_mix) every.push_back(info.family);
  }
  return balanced(every);
}

Family FamilyMix::draw(Rng& rng) const { return families[rng.weighted(weights)]; }

std::vector<Family> parse_families(std::string_view comma_list) {
  std::vector<Family> out;
  const auto add = [&](Family f) {
    for (Family g : out) {
      if (g == f) return;
    }
    out.push_back(f);
  };
  std::size_t start = 0;
  while (start <= comma_list.size()) {
    const std::size_t end = std::min(comma_list.find(',', start), comma_list.size());
    const std::string_view name = comma_list.substr(start, end - start);
    start = end + 1;
    if (name.empty()) continue;
    if (name == "unknown" || name == "hard-negatives") {
      for (const FamilyInfo& info : kFamilies) {
        // A family the rule labels whatever it draws is no unknown family: by name only.
        if (info.target == GestureClass::Unknown && !info.labelled_by_rule && (name == "unknown" || info.hard_negative)) {
          add(info.family);
        }
      }
    } else if (const auto f = family_from_name(name)) {
      add(*f);
    } else {
      throw std::invalid_argument("unknown gesture family '" + std::string(name) +
                                  "' (see handloco synth --help for the list)");
    }
  }
  if (out.empty()) throw std::invalid_argument("no gesture family given");
  return out;
}

}  // namespace handloco::synth
