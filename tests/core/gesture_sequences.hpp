#pragma once
// Labelled gesture SEQUENCES built from the stick hands (test_hands.hpp), for
// the gesture filter, smoothing and comfort tests until the synthesizer's
// sequences exist: holds of fist / pointing / flat, hard negatives (a half-
// extended index, between fist and pointing or pointing and flat), blended
// transitions labelled `excluded`, joint and wrist noise, a moving wrist and,
// optionally, tracking dropouts (inactive rows) inside holds.
//
// The hand-built model reads only the index and middle fingertips; the hard
// negatives sit just on the unknown side of its decision boundaries, so its
// per-frame argmax, under the joint noise, now and then says fist or pointing
// there: the raw mode triggers and flickers, which is what the filter is for.

#include <Eigen/Geometry>
#include <cmath>
#include <cstdint>
#include <numbers>
#include <random>
#include <string>
#include <vector>

#include "core/test_hands.hpp"
#include "handloco/io/capture.hpp"
#include "handloco/pipe/config.hpp"

namespace handloco::test {

// The recommended config with the gesture filter set for the hand-built model:
// its most confident fist is p = 0.79, below the default enter threshold (0.9,
// chosen for trained models), so fists would never engage. Enter 0.7, exit 0.4,
// dwell 30 ms, exit dwell 30 ms: measured with `handloco tune-filter` on these
// sequences (docs/comfort.md).
inline PipelineParams hand_built_config() {
  PipelineParams p = default_config();
  p.filter.enter_probability = 0.7;
  p.filter.exit_probability = 0.4;
  p.filter.dwell_ms = 30.0;
  p.filter.exit_dwell_ms = 30.0;
  return p;
}

// A stick hand between two poses: each joint's wrist-relative position lerped
// by `blend` (0: a, 1: b); orientations are the wrist's in both.
inline HandFrame blended_stick_hand(StickPose a, StickPose b, double blend, const Pose& wrist, std::int64_t t_ns,
                                    Hand hand = Hand::Right) {
  HandFrame fa = stick_hand(a, wrist, t_ns, hand);
  const HandFrame fb = stick_hand(b, wrist, t_ns, hand);
  const auto w = static_cast<float>(blend);
  for (std::size_t j = 0; j < kJointCount; ++j) {
    fa.joints[j].position = (1.0f - w) * fa.joints[j].position + w * fb.joints[j].position;
  }
  return fa;
}

// Gaussian noise on every joint position (sigma in metres); the wrist gets its own sigma.
inline void add_noise(HandFrame& frame, double joint_sigma_m, double wrist_sigma_m, std::mt19937& rng) {
  std::normal_distribution<float> joint(0.0f, static_cast<float>(joint_sigma_m));
  std::normal_distribution<float> wrist(0.0f, static_cast<float>(wrist_sigma_m));
  const Eigen::Vector3f w(wrist(rng), wrist(rng), wrist(rng));
  for (std::size_t j = 0; j < kJointCount; ++j) {
    // Wrist noise moves the whole hand (the tracker's root jitters); joint noise is per joint.
    frame.joints[j].position += w;
    if (j != index_of(Joint::Wrist)) frame.joints[j].position += Eigen::Vector3f(joint(rng), joint(rng), joint(rng));
  }
}

struct SequenceOptions {
  unsigned seed = 1;
  int segments = 40;                // holds, each followed by a transition
  double frame_hz = 72.0;
  double joint_noise_m = 0.0015;
  double wrist_noise_m = 0.001;
  double transition_s = 0.15;       // blended, labelled `excluded`
  double min_hold_s = 0.6;
  double max_hold_s = 2.0;
  bool hard_negatives = true;       // half-extended index holds, labelled `unknown`
  bool dropouts = false;            // an inactive stretch (0.1..0.5 s) in some fist holds
  Hand hand = Hand::Right;
};

// A session's rows for one hand, in time order, with head poses (a still head
// at 1.6 m), starting at t = 0.
inline std::vector<CaptureRow> labelled_sequence(const SequenceOptions& o) {
  std::mt19937 rng(o.seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const auto frame_ns = static_cast<std::int64_t>(std::llround(1e9 / o.frame_hz));
  std::vector<CaptureRow> rows;
  std::int64_t t = 0;
  Eigen::Vector3d wrist_p(0.15, 1.1, -0.35);
  double yaw = 0.0;

  struct Hold {
    StickPose a, b;
    double blend;
    const char* label;
  };
  Hold previous{StickPose::Flat, StickPose::Flat, 0.0, "unknown"};
  Pose head;
  head.position = {0.0, 1.6, 0.0};

  const auto emit = [&](const Hold& h, double blend, const char* label, const Eigen::Vector3d& velocity,
                        double yaw_rate, bool active) {
    Pose wrist;
    wrist.position = wrist_p;
    wrist.orientation = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitY());
    CaptureRow row;
    row.frame = blended_stick_hand(h.a, h.b, blend, wrist, t, o.hand);
    add_noise(row.frame, o.joint_noise_m, o.wrist_noise_m, rng);
    row.frame.active = active;
    if (!active) {
      for (auto& j : row.frame.joints) j.flags = 0;
    }
    row.label = label;
    row.head = head;
    rows.push_back(row);
    const double dt = 1.0 / o.frame_hz;
    wrist_p += velocity * dt;
    yaw += yaw_rate * dt;
    // Keep the hand within reach of where it started.
    wrist_p = wrist_p.cwiseMax(Eigen::Vector3d(-0.3, 0.8, -0.6)).cwiseMin(Eigen::Vector3d(0.5, 1.4, -0.1));
    t += frame_ns;
  };

  for (int s = 0; s < o.segments; ++s) {
    const double pick = u(rng);
    Hold hold;
    if (pick < 0.3) {
      hold = {StickPose::Fist, StickPose::Fist, 0.0, "fist"};
    } else if (pick < 0.6) {
      hold = {StickPose::Pointing, StickPose::Pointing, 0.0, "pointing"};
    } else if (pick < 0.8 || !o.hard_negatives) {
      hold = {StickPose::Flat, StickPose::Flat, 0.0, "unknown"};
    } else if (pick < 0.9) {
      // A fist half opened (index and middle 50..55 % of the way to flat): the
      // hand-built model's unknown logit just wins, with noise flipping it.
      hold = {StickPose::Fist, StickPose::Flat, 0.50 + 0.05 * u(rng), "unknown"};
    } else {
      // Pointing with the middle finger 80..84 % out: unknown just wins over pointing.
      hold = {StickPose::Pointing, StickPose::Flat, 0.80 + 0.04 * u(rng), "unknown"};
    }
    // Transition from the previous hold's hand to this one's: its first half is
    // labelled excluded, its second half already carries the new label (the
    // label's onset is the hand halfway between the two poses).
    const int transition_frames = static_cast<int>(std::lround(o.transition_s * o.frame_hz));
    for (int i = 0; i < transition_frames; ++i) {
      const double k = (i + 1.0) / (transition_frames + 1.0);
      // Blend in joint space through the two holds' endpoints.
      Pose wrist;
      wrist.position = wrist_p;
      wrist.orientation = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitY());
      HandFrame from = blended_stick_hand(previous.a, previous.b, previous.blend, wrist, t, o.hand);
      const HandFrame to = blended_stick_hand(hold.a, hold.b, hold.blend, wrist, t, o.hand);
      for (std::size_t j = 0; j < kJointCount; ++j) {
        from.joints[j].position = (1.0f - static_cast<float>(k)) * from.joints[j].position +
                                  static_cast<float>(k) * to.joints[j].position;
      }
      add_noise(from, o.joint_noise_m, o.wrist_noise_m, rng);
      CaptureRow row;
      row.frame = from;
      row.label = k < 0.5 ? "excluded" : hold.label;
      row.head = head;
      rows.push_back(row);
      t += frame_ns;
    }
    // The hold: fists move the wrist, pointing turns it, others drift.
    const double hold_s = o.min_hold_s + (o.max_hold_s - o.min_hold_s) * u(rng);
    const int frames = static_cast<int>(hold_s * o.frame_hz);
    const double angle = 2.0 * std::numbers::pi * u(rng);
    const double speed = hold.label == std::string("fist") ? 0.05 + 0.3 * u(rng) : 0.01;
    const Eigen::Vector3d velocity(speed * std::cos(angle), 0.3 * speed * (u(rng) - 0.5), speed * std::sin(angle));
    const double yaw_rate = hold.label == std::string("pointing") ? (u(rng) - 0.5) * 1.5 : 0.0;
    int dropout_start = -1, dropout_frames = 0;
    if (o.dropouts && hold.label == std::string("fist") && u(rng) < 0.5) {
      dropout_frames = static_cast<int>((0.1 + 0.4 * u(rng)) * o.frame_hz);
      dropout_start = frames / 3;
    }
    for (int i = 0; i < frames; ++i) {
      const bool active = !(i >= dropout_start && i < dropout_start + dropout_frames);
      emit(hold, hold.blend, hold.label, velocity, yaw_rate, active);
    }
    previous = hold;
  }
  return rows;
}

}  // namespace handloco::test
