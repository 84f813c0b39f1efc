#pragma once
// The interlock: a second, interpretable opinion on the classifier's motions.
// A motion may start only when the MLP (through the gesture filter) and a
// finger-state check read from the joints' positions agree:
//
//   fist     : every long finger curled: its flexion >= fist_min_flexion_deg
//              and its middle joint bent >= fist_min_middle_joint_deg (a curl,
//              not a finger bent at the knuckle alone: the label rule's
//              "curled" asks the same of the middle joint, pose_rule.hpp); the
//              thumb is ignored (over, beside or tucked in are all fists)
//   pointing : the index extended (flexion <= pointing_index_max_flexion_deg)
//              and middle, ring and little not extended (each >=
//              pointing_others_min_flexion_deg; low enough that fingers resting
//              on the thumb, ASL's D, still count), bent at the knuckle (each >=
//              pointing_others_min_knuckle_deg: a claw, curled at the middle
//              joint alone, is not folded) and at the middle joint (each >=
//              pointing_others_min_middle_joint_deg: nor is a finger bent at the
//              knuckle alone); the label rule's "folded" asks both, pose_rule.hpp.
//              A hand with every joint in one plane (a 2-D source) is asked
//              for the whole flexion alone: it shows no knuckle to read.
//
// A finger's flexion is the sum of the angles between successive segments of
// wrist → proximal → intermediate → distal → tip, degrees: 0 for a straight
// finger in line with the palm, about 220 for the real Quest fist. The wrist,
// not the metacarpal joint, starts the chain because MediaPipe and WebXR
// captures without metacarpals must be checked the same way. Positions only,
// no orientations: the check does not share the pose model's inputs' failure
// modes, and every source has them.
//
// In the pipe (pipeline.hpp) it acts after the gesture filter: an onset the
// filter makes (a new motion) is held back, the view fixed, until the fingers
// have shown that motion for dwell_ms (SteadyVerdict: one noisy frame of a
// hand at the boundary is not enough); a motion under way is the filter's to
// end (also one the filter resumes after a tracking gap). Holding the
// onset rather than vetoing the frames before it keeps the filter's dwell
// running, so the interlock costs latency only where the fingers lag the
// filter, and a loose frame inside a long fist cannot cut it in two (two short
// fists are the home gesture). `handloco eval` counts per frame, every frame
// as an onset: apply_interlock moves a refused class's probability onto
// unknown. Thresholds and what the
// interlock costs and saves on every real set: docs/interlock.md.

#include <array>
#include <cstdint>
#include <optional>
#include <span>

#include "handloco/hand/hand_frame.hpp"
#include "handloco/pipe/locomotion.hpp"

namespace handloco {

struct InterlockParams {
  bool enabled = false;  // PipelineParams{} is the bare pipe; default_config() turns it on
  double fist_min_flexion_deg = 150.0;
  double fist_min_middle_joint_deg = 50.0;
  double pointing_index_max_flexion_deg = 120.0;
  double pointing_others_min_flexion_deg = 95.0;
  // Off by default (every finger passes: the knuckle's flexion is signed, within +-180, the
  // middle joint's >= 0), so the shipped pipe is as it was; a model retrained for loosely
  // folded points needs them (assets/models/README.md, "Retraining for Monado's hands":
  // 10 and 25, with the whole flexion at 85).
  double pointing_others_min_knuckle_deg = -180.0;
  double pointing_others_min_middle_joint_deg = 0.0;
  // How long the fingers must have shown a motion, on consecutive usable
  // frames, before its onset may pass (SteadyVerdict); 0: this frame alone.
  double dwell_ms = 20.0;

  // Throws std::invalid_argument unless every threshold is within [0, 360] (the
  // knuckle's, a signed angle, within [-180, 180]) and dwell_ms is finite and >= 0.
  void validate() const;
};

// What the interlock reads of index, middle, ring and little (degrees).
struct FingerFlexion {
  std::array<float, 4> whole{};         // the sum of the chain's angles
  std::array<float, 4> middle_joint{};  // the angle at the middle (PIP) joint alone
  // The knuckle's (MCP's) flexion: wrist -> proximal against proximal -> intermediate, both
  // projected onto the plane normal to the line across the knuckles (index to little), signed:
  // positive toward the palm.
  std::array<float, 4> knuckle{};
  // Every joint in one plane through the wrist and the knuckles (within 0.1 mm): a 2-D
  // source's hand (z = 0), whose flexion toward the camera is lost. Its knuckles and middle
  // joints show no flexion to read, so pointing asks it for the whole flexion alone.
  bool planar = false;
};

// The long fingers' flexion, or nullopt when a joint the chain needs has no
// valid position or two joints coincide.
std::optional<FingerFlexion> long_finger_flexion(const HandFrame& frame);

// Which motions the finger states allow.
struct InterlockVerdict {
  bool fist = true;
  bool pointing = true;
};

InterlockVerdict interlock_verdict(const FingerFlexion& flexion, const InterlockParams& params);
// For a frame: a frame whose flexion cannot be read allows no motion.
InterlockVerdict interlock_verdict(const HandFrame& frame, const InterlockParams& params);

// The verdict over time: a motion is allowed once the fingers have shown it on
// consecutive usable frames for dwell_ms, timed as the gesture filter times
// its dwell (the first frame counts 0, each next one its interval; at least
// two frames when dwell_ms > 0). The filter asks the classifier for its dwell
// before a motion starts; this asks the same of the finger states, so one
// frame of tracker noise on a hand at the boundary (a finger half out whose
// flexion wobbles across a threshold) cannot start a motion. A frame that is
// not usable (gated), or a forward gap longer than max_frame_gap_ms, ends
// every run, as it ends the filter's dwell.
class SteadyVerdict {
 public:
  SteadyVerdict(double dwell_ms, double max_frame_gap_ms) : dwell_ms_(dwell_ms), max_frame_gap_ms_(max_frame_gap_ms) {}
  // `frame` is this frame's verdict (ignored when !usable).
  InterlockVerdict update(std::int64_t t_ns, bool usable, const InterlockVerdict& frame);

 private:
  struct Run {
    double ms = 0.0;
    int frames = 0;
  };
  bool step(Run& run, bool shown, double dt_ms) const;

  double dwell_ms_;
  double max_frame_gap_ms_;
  Run fist_{}, pointing_{};
  std::optional<std::int64_t> last_t_ns_;
};

// The pipe's rule, for every stream of modes that should behave as the pipe
// does (pipeline.cpp, handloco tune-filter): the filter's `decided` mode is an
// onset when it is a motion other than `applied` (the mode the pipe used at
// the last frame the filter could use: a gated frame, a tracking gap the
// filter may resume from, ends no motion); an onset the verdict does not
// allow is held (Fixed), a motion under way passes.
Mode hold_onset(Mode decided, Mode applied, const InterlockVerdict& verdict);

// hold_onset over a stream of frames, keeping `applied` for it and the finger
// states' runs (SteadyVerdict): the pipe's channels and the filter sweep both
// step one, so the two cannot drift apart.
class OnsetHold {
 public:
  OnsetHold(double dwell_ms, double max_frame_gap_ms) : steady_(dwell_ms, max_frame_gap_ms) {}
  // The mode to apply: `decided` held or passed by the fingers' steady verdict
  // (`fingers`: this frame's own verdict; nullptr: no check, `decided`
  // passes), remembered as the reference unless the frame is `gated`.
  Mode apply(Mode decided, std::int64_t t_ns, bool gated, const InterlockVerdict* fingers) {
    const Mode applied =
        fingers != nullptr ? hold_onset(decided, reference_, steady_.update(t_ns, !gated, *fingers)) : decided;
    if (!gated) reference_ = applied;
    return applied;
  }

 private:
  SteadyVerdict steady_;
  Mode reference_ = Mode::Fixed;  // the mode applied at the last frame the filter could use
};

// Moves the probability of each class the verdict vetoes onto `unknown`, in
// place (indices into the model's outputs). The sum is unchanged (but for
// rounding: unknown never exceeds 1).
void apply_interlock(const InterlockVerdict& verdict, int fist, int pointing, int unknown,
                     std::span<float> probabilities);

}  // namespace handloco
