#pragma once
// Sequences: hands moving through gestures over time, for the gesture filter
// (hysteresis, dwell, latency) and for replay demos.
//
// A hand's track is a chain of segments. Segment k starts with a transition
// from segment k-1's pose: over transition_ns the joint angles blend with an
// ease-in/out (smoothstep) weight, then the pose is held (with a little
// sway) until the next segment starts; the wrist holds still during the
// transition and moves during the hold (a fist translates, a pointing hand
// turns, an unknown hand drifts or moves somewhere new).
//
// Labels, exactly (integer ns; s = start_ns, T = transition_ns, t the frame time):
//   4 (t - s) <  T         : segment k-1's label (the first quarter)
//   T <= 4 (t - s) < 3 T   : "excluded" (the middle half of the blend)
//   4 (t - s) >= 3 T       : segment k's label
// The onset of segment k's gesture is the blend's midpoint, s + T / 2 (the
// angles are exactly halfway there); the label switches there in the sense
// that the excluded stretch is centred on it. A frame whose pose (sway
// included) the label rule (pose_rule.hpp) does not give that same label is
// "excluded" too, and a frame where the tracker lost the hand (a dropout:
// inactive, no valid joints) is "excluded". events_csv() lists every
// segment's times, so latencies can be measured against the exact onsets.

#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "handloco/synth/gestures.hpp"
#include "handloco/synth/output.hpp"
#include "handloco/synth/skeleton.hpp"
#include "handloco/synth/tracker_noise.hpp"

namespace handloco::synth {

enum class WristMotion : std::uint8_t { Hold, Translate, Rotate, Drift, Reposition };
std::string_view motion_name(WristMotion m);

struct Segment {
  Family family = Family::Relaxed;
  HandPose pose;
  std::string label;                // the held pose's label (family_label)
  std::int64_t start_ns = 0;        // the transition into `pose` begins
  std::int64_t transition_ns = 0;   // 0 for a track's first segment; a multiple of 4
  std::int64_t end_ns = 0;          // the next segment's start_ns, or the sequence's end
  WristMotion motion = WristMotion::Hold;
  Pose wrist_from, wrist_to;        // the wrist (right-hand form) at the hold's start and end

  std::int64_t onset_ns() const { return start_ns + transition_ns / 2; }
  std::int64_t hold_start_ns() const { return start_ns + transition_ns; }
};

struct Dropout {
  std::int64_t start_ns = 0;
  std::int64_t end_ns = 0;  // exclusive
};

struct HandTrack {
  Hand hand = Hand::Right;
  bool main = false;  // the locomotion hand (the other one only does unknown things)
  HandSkeleton skeleton;
  std::vector<Segment> segments;  // contiguous and in time order
  std::vector<Dropout> dropouts;  // in time order, not overlapping
  // Slow sway while holding: amplitudes and per-hand phases.
  float sway_angle_deg = 2.0f;
  float sway_position_m = 0.003f;
  float sway_rotation_deg = 1.0f;
  std::array<float, 8> sway_phase{};
};

struct Sequence {
  double rate_hz = 90.0;
  std::int64_t duration_ns = 0;
  Pose head;  // stage space; it sways slowly too
  std::vector<HandTrack> hands;  // row order within a frame
  std::string description;       // for the capture's `# source`
};

struct SequenceOptions {
  std::uint64_t seed = 1;
  double duration_s = 60.0;
  double rate_hz = 90.0;
  std::vector<Hand> hands = {Hand::Left, Hand::Right};
  Hand main_hand = Hand::Right;
  // The main hand's gestures: fist, pointing, unknown (hard negatives twice
  // as often); the other hand always draws from the unknown families.
  FamilyMix mix = FamilyMix::all();
  SizeVariation size;
  TrackerNoise noise;
};

// A random session: the main hand alternates fist and pointing holds (1-3.5 s,
// the wrist translating or turning) with releases and hard negatives
// (0.6-2.5 s), transitions 100-300 ms; the other hand does unknown things.
// Dropouts at noise.dropouts_per_second.
Sequence random_sequence(const SequenceOptions& options);

// One hand at one instant.
struct HandState {
  HandPose pose;      // sway included
  Pose wrist;         // right-hand form, stage space
  std::string_view label;
  bool lost = false;  // inside a dropout
  std::size_t segment = 0;
};
HandState state_at(const HandTrack& track, std::int64_t t_ns);
Pose head_at(const Sequence& sequence, std::int64_t t_ns);

// Number of frames: every k with frame_time_ns(k) < duration_ns.
std::int64_t frame_count(const Sequence& sequence);

// Every frame of every hand, tracker noise added (its own stream from
// noise_seed), in time order.
void render_sequence(const Sequence& sequence, const TrackerNoise& noise, std::uint64_t noise_seed,
                     const RowSink& sink);

// One row per segment and per dropout: kind, hand, index, family, label,
// start_ns, onset_ns, hold_start_ns, end_ns, motion (docs/synthesizer.md).
std::string events_csv(const Sequence& sequence);

}  // namespace handloco::synth
