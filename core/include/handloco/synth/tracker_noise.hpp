#pragma once
// What a hand tracker adds to a true hand: jitter on every joint and on the
// hand as a whole, joints it reports as untracked (inferred) or invalid, and,
// in sequences, moments when it loses the hand altogether.

#include <array>
#include <cstdint>

#include "handloco/hand/hand_frame.hpp"

namespace handloco::synth {

class Rng;

struct TrackerNoise {
  // Independent per joint (stage space), standard deviations.
  float joint_position_sd_m = 0.0015f;
  float joint_orientation_sd_deg = 2.0f;
  // The whole hand shifted and turned about its wrist together.
  float hand_position_sd_m = 0.002f;
  float hand_orientation_sd_deg = 1.0f;
  // Depth noise, for sources that see the hand from one camera (MediaPipe
  // and other RGB trackers: their depth, along the camera axis, is their
  // weakest coordinate). Off by default (a headset's tracker triangulates).
  // Along stage Z, the axis an operator facing -Z sees along: each joint gets
  // an independent offset of depth_joint_sd_m, and each long finger and the
  // thumb one of depth_finger_sd_m that grows from 0 at its first joint to the
  // whole at its tip, as a finger pointing at the camera collapses in depth.
  float depth_joint_sd_m = 0.0f;
  float depth_finger_sd_m = 0.0f;
  // Depth compression, for the same sources: a single camera's network can
  // underestimate how far a joint lies in front of or behind the wrist (a fist's
  // fingers "intersecting with the palm", google-ai-edge/mediapipe#2845). Each
  // frame, every joint's offset from the wrist along stage Z is scaled by a
  // factor drawn uniformly from [1 - depth_compression, 1]; 0 (the default) is off.
  float depth_compression = 0.0f;
  // Sequences: how long the jitter persists (first-order low pass, so that
  // consecutive frames are correlated as a tracker's smoothing makes them);
  // 0 gives white noise.
  float correlation_time_s = 0.05f;
  // Per frame: the chance that 1..max_invalid_joints joints are reported
  // invalid (70 %: no valid bits at all; 30 %: position without orientation),
  // and the chance that 1..4 joints are valid but only inferred (tracked bits
  // cleared), which consumers must accept.
  double invalid_joints_rate = 0.01;
  int max_invalid_joints = 3;
  double untracked_joints_rate = 0.05;
  // Sequences: the tracker losing the hand (inactive frames), per second, and
  // how long each loss lasts.
  double dropouts_per_second = 0.04;
  double dropout_min_s = 0.1;
  double dropout_max_s = 0.5;

  static TrackerNoise none() {
    TrackerNoise n;
    n.joint_position_sd_m = n.hand_position_sd_m = 0.0f;
    n.joint_orientation_sd_deg = n.hand_orientation_sd_deg = 0.0f;
    n.invalid_joints_rate = n.untracked_joints_rate = n.dropouts_per_second = 0.0;
    return n;
  }
};

// Jitter state of one hand across frames (sequences); a fresh state per
// frame gives independent draws.
class TrackerNoiseState {
 public:
  explicit TrackerNoiseState(const TrackerNoise& noise) : noise_(noise) {}

  // Adds jitter and flag changes to an active frame in place. `dt_s` is the
  // time since this state's last frame (ignored for the first).
  void apply(HandFrame& frame, double dt_s, Rng& rng);

 private:
  void add_depth_noise(HandFrame& frame, Rng& rng) const;
  void compress_depth(HandFrame& frame, Rng& rng) const;
  // One low-passed standard normal per value: hand (6), then 6 per joint.
  static constexpr std::size_t kValues = 6 + 6 * kJointCount;
  void advance(double dt_s, Rng& rng);

  TrackerNoise noise_;
  std::array<double, kValues> state_{};
  bool started_ = false;
};

// A hand the tracker has lost: inactive, every joint invalid.
void make_dropout(HandFrame& frame);

}  // namespace handloco::synth
