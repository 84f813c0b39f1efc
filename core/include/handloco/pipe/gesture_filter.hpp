#pragma once
// The gesture filter: between the per-frame classifier and locomotion, it turns
// noisy class probabilities into a mode an operator can trust.
//
//   averaging     optional: the fist and pointing probabilities are first
//                 averaged over time (an exponential moving average with time
//                 constant probability_time_constant_ms, alpha = 1 − exp(−dt/τ)),
//                 so frame-to-frame classifier noise cannot cross a threshold
//                 on its own; restarts from the first usable frame after a loss.
//   quality gate  a frame whose hand is inactive, whose wrist or required
//                 joints are invalid or non-finite (FeatureStatus != Ok), or
//                 that the runtime flags as low-confidence, is not evidence:
//                 the mode is Fixed for that frame (the safe state) and the
//                 engaged mode is SUSPENDED, not forgotten.
//   hysteresis    a mode becomes a candidate when its class probability reaches
//                 enter_probability; once engaged it holds while the
//                 probability stays at or above exit_probability (< enter), so
//                 a probability hovering near one threshold cannot toggle it.
//   dwell         a candidate engages only after dwell_ms of consecutive frames
//                 at or above enter (at least two frames, whatever the clock
//                 says); an engaged mode ends after exit_dwell_ms below exit.
//   resume        the first usable frame after a loss (gate or a time gap
//                 longer than the pipe's max_frame_gap_ms) resumes the suspended mode at
//                 once, without a new dwell, if the loss lasted at most
//                 resume_window_ms and the class is still at or above exit.
//                 GestureDecision::reacquired marks that frame: the pipe
//                 re-anchors there, so the hand having moved while lost never
//                 moves the view.
//   fixed         everything else: unknown, low probabilities, no candidate.
//
// Time is the frames' own t_ns. A frame's interval dt = t - t_prev counts at
// most max_frame_gap_ms towards a dwell; a repeated or backwards timestamp
// counts 0; a forward gap larger than max_frame_gap_ms is a loss. So a
// jumping clock can neither engage a mode early nor keep one alive.
// Per frame, no allocation.

#include <array>
#include <cstdint>
#include <optional>
#include <string_view>

#include "handloco/pipe/features.hpp"
#include "handloco/pipe/locomotion.hpp"

namespace handloco {

struct GestureFilterParams {
  bool enabled = false;            // off: the reference design's argmax rule, gate = features only
  double enter_probability = 0.8;  // (0, 1]
  double exit_probability = 0.5;   // [0, enter_probability]
  double dwell_ms = 50.0;          // >= 0
  double exit_dwell_ms = 0.0;      // >= 0
  double resume_window_ms = 500.0;  // >= 0; 0: never resume without a new dwell
  double probability_time_constant_ms = 0.0;  // >= 0; 0: no averaging
};

// What one frame tells the filter about the locomotion hand.
struct GestureEvidence {
  std::int64_t t_ns = 0;
  FeatureStatus features = FeatureStatus::HandInactive;  // Ok: probabilities are set
  bool low_confidence = false;  // the runtime's own flag (or an untracked wrist, if so configured)
  std::array<float, 3> probabilities{};  // p_fist, p_pointing, p_unknown (only read when usable)
  // The per-frame rule's mode: argmax over ALL the model's classes (extra
  // classes act as unknown). What the filter returns when it is disabled.
  Mode argmax = Mode::Fixed;

  bool usable() const { return features == FeatureStatus::Ok && !low_confidence; }
};

// Evidence from a usable frame with just these three classes (tests, streams).
GestureEvidence evidence_of(std::int64_t t_ns, std::array<float, 3> probabilities);

enum class FilterState : std::uint8_t {
  Idle,       // fixed, no candidate
  Candidate,  // fixed, a mode is dwelling
  Engaged,    // a mode is applied (possibly in its exit dwell)
  Gated,      // fixed: this frame is not usable (a suspended mode may resume)
};

std::string_view filter_state_name(FilterState state);  // "idle", "candidate", "engaged", "gated"

struct GestureDecision {
  Mode mode = Mode::Fixed;
  FilterState state = FilterState::Idle;
  bool reacquired = false;  // first usable frame after a loss: re-anchor here
  bool resumed = false;     // ... and the suspended mode came straight back
};

class GestureFilter {
 public:
  // Throws std::invalid_argument for parameters outside the ranges above or a
  // max_frame_gap_ms <= 0 (the pipe's TimingParams::max_frame_gap_ms).
  explicit GestureFilter(GestureFilterParams params = {}, double max_frame_gap_ms = 100.0);

  const GestureDecision& update(const GestureEvidence& evidence);
  // Back to Idle, forgetting any suspended mode and the clock.
  void reset();

  const GestureDecision& last() const { return decision_; }
  const GestureFilterParams& params() const { return params_; }

 private:
  const GestureDecision& decide_unfiltered(const GestureEvidence& evidence, bool gap);
  void lose(double elapsed_ms);

  GestureFilterParams params_;
  double max_frame_gap_ms_;
  GestureDecision decision_;
  std::optional<std::int64_t> previous_t_ns_;
  Mode engaged_ = Mode::Fixed;
  Mode candidate_ = Mode::Fixed;  // Fixed: none
  double candidate_ms_ = 0.0;     // time the candidate has held, after its first frame
  int candidate_frames_ = 0;
  double below_exit_ms_ = 0.0;    // time the engaged mode has been below exit (exit dwell)
  bool below_exit_ = false;
  Mode suspended_ = Mode::Fixed;  // the engaged mode a loss interrupted
  bool lost_ = false;
  double lost_ms_ = 0.0;
  std::array<double, 2> averaged_{};
  bool averaged_primed_ = false;
};

void validate(const GestureFilterParams& params);  // throws std::invalid_argument

}  // namespace handloco
