// The gesture filter; gesture_filter.hpp has the rules.

#include "handloco/pipe/gesture_filter.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace handloco {
namespace {

bool finite_at_least(double value, double minimum) { return std::isfinite(value) && value >= minimum; }

// Index into probabilities of the class that drives `mode` (Fixed has none).
std::size_t class_of(Mode mode) { return mode == Mode::Rotation ? 1 : 0; }

}  // namespace

std::string_view filter_state_name(FilterState state) {
  switch (state) {
    case FilterState::Idle: return "idle";
    case FilterState::Candidate: return "candidate";
    case FilterState::Engaged: return "engaged";
    case FilterState::Gated: return "gated";
  }
  return "idle";
}

GestureEvidence evidence_of(std::int64_t t_ns, std::array<float, 3> probabilities) {
  GestureEvidence e;
  e.t_ns = t_ns;
  e.features = FeatureStatus::Ok;
  e.probabilities = probabilities;
  const auto best = std::max_element(probabilities.begin(), probabilities.end()) - probabilities.begin();
  e.argmax = best == 0 ? Mode::Translation : (best == 1 ? Mode::Rotation : Mode::Fixed);
  return e;
}

void validate(const GestureFilterParams& p) {
  const auto fail = [](const std::string& what) { throw std::invalid_argument("gesture filter: " + what); };
  if (!(std::isfinite(p.enter_probability) && p.enter_probability > 0.0 && p.enter_probability <= 1.0))
    fail("enter_probability must be in (0, 1]");
  if (!(std::isfinite(p.exit_probability) && p.exit_probability >= 0.0 && p.exit_probability <= p.enter_probability))
    fail("exit_probability must be in [0, enter_probability]");
  if (!finite_at_least(p.dwell_ms, 0.0)) fail("dwell_ms must be >= 0");
  if (!finite_at_least(p.exit_dwell_ms, 0.0)) fail("exit_dwell_ms must be >= 0");
  if (!finite_at_least(p.resume_window_ms, 0.0)) fail("resume_window_ms must be >= 0");
  if (!finite_at_least(p.probability_time_constant_ms, 0.0)) fail("probability_time_constant_ms must be >= 0");
}

GestureFilter::GestureFilter(GestureFilterParams params, double max_frame_gap_ms)
    : params_(params), max_frame_gap_ms_(max_frame_gap_ms) {
  validate(params_);
  if (!(std::isfinite(max_frame_gap_ms_) && max_frame_gap_ms_ > 0.0)) {
    throw std::invalid_argument("gesture filter: max_frame_gap_ms must be > 0");
  }
}

void GestureFilter::reset() {
  decision_ = {};
  previous_t_ns_.reset();
  engaged_ = candidate_ = suspended_ = Mode::Fixed;
  candidate_ms_ = below_exit_ms_ = lost_ms_ = 0.0;
  candidate_frames_ = 0;
  below_exit_ = lost_ = false;
  averaged_ = {};
  averaged_primed_ = false;
}

void GestureFilter::lose(double elapsed_ms) {
  if (!lost_) {
    lost_ = true;
    lost_ms_ = 0.0;
    suspended_ = engaged_;
  }
  lost_ms_ += elapsed_ms;
  averaged_primed_ = false;
  engaged_ = candidate_ = Mode::Fixed;
  candidate_ms_ = 0.0;
  candidate_frames_ = 0;
  below_exit_ = false;
}

const GestureDecision& GestureFilter::update(const GestureEvidence& evidence) {
  // The frame interval: raw for deciding a gap, clamped for counting time.
  double raw_ms = 0.0;
  if (previous_t_ns_) raw_ms = static_cast<double>(evidence.t_ns - *previous_t_ns_) * 1e-6;
  previous_t_ns_ = evidence.t_ns;
  const bool gap = raw_ms > max_frame_gap_ms_;
  const double dt_ms = std::clamp(raw_ms, 0.0, max_frame_gap_ms_);

  decision_ = {};
  if (!params_.enabled) return decide_unfiltered(evidence, gap);

  if (gap) lose(raw_ms);
  if (!evidence.usable()) {
    if (!gap) lose(dt_ms);
    decision_.state = FilterState::Gated;
    return decision_;
  }

  // The probabilities judged: this frame's, or their running average.
  const std::array<double, 2> now{evidence.probabilities[0], evidence.probabilities[1]};
  if (!averaged_primed_ || params_.probability_time_constant_ms <= 0.0) {
    averaged_ = now;
    averaged_primed_ = true;
  } else {
    const double alpha = 1.0 - std::exp(-dt_ms / params_.probability_time_constant_ms);
    for (std::size_t i = 0; i < 2; ++i) averaged_[i] += alpha * (now[i] - averaged_[i]);
  }
  const auto& p = averaged_;
  if (lost_) {
    decision_.reacquired = true;
    if (suspended_ != Mode::Fixed && lost_ms_ <= params_.resume_window_ms &&
        p[class_of(suspended_)] >= params_.exit_probability) {
      engaged_ = suspended_;
      decision_.resumed = true;
    }
    suspended_ = Mode::Fixed;
    lost_ = false;
    lost_ms_ = 0.0;
  }

  if (engaged_ != Mode::Fixed) {
    if (p[class_of(engaged_)] >= params_.exit_probability) {
      below_exit_ = false;
    } else {
      below_exit_ms_ = below_exit_ ? below_exit_ms_ + dt_ms : 0.0;
      below_exit_ = true;
      if (below_exit_ms_ >= params_.exit_dwell_ms) {
        engaged_ = Mode::Fixed;
        below_exit_ = false;
      }
    }
  }

  if (engaged_ == Mode::Fixed) {
    // The strongest of fist and pointing at or above enter is the candidate.
    Mode best = Mode::Fixed;
    if (p[0] >= params_.enter_probability && p[0] >= p[1]) {
      best = Mode::Translation;
    } else if (p[1] >= params_.enter_probability) {
      best = Mode::Rotation;
    }
    if (best != candidate_) {
      candidate_ = best;
      candidate_ms_ = 0.0;
      candidate_frames_ = best == Mode::Fixed ? 0 : 1;
    } else if (best != Mode::Fixed) {
      candidate_ms_ += dt_ms;
      ++candidate_frames_;
    }
    // A positive dwell needs two frames at least, so one frame after a clock
    // jump cannot satisfy it on its own.
    const bool dwelt = candidate_ms_ >= params_.dwell_ms && (params_.dwell_ms <= 0.0 || candidate_frames_ >= 2);
    if (candidate_ != Mode::Fixed && dwelt) {
      engaged_ = candidate_;
      candidate_ = Mode::Fixed;
      candidate_ms_ = 0.0;
      candidate_frames_ = 0;
      below_exit_ = false;
    }
  }

  decision_.mode = engaged_;
  decision_.state = engaged_ != Mode::Fixed    ? FilterState::Engaged
                    : candidate_ != Mode::Fixed ? FilterState::Candidate
                                                : FilterState::Idle;
  return decision_;
}

const GestureDecision& GestureFilter::decide_unfiltered(const GestureEvidence& evidence, bool gap) {
  // The reference design: argmax per frame; only the features gate it.
  if (evidence.features != FeatureStatus::Ok) {
    lost_ = true;
    decision_.state = FilterState::Gated;
    return decision_;
  }
  decision_.reacquired = lost_ || gap;
  lost_ = false;
  decision_.mode = evidence.argmax;
  decision_.state = evidence.argmax != Mode::Fixed ? FilterState::Engaged : FilterState::Idle;
  return decision_;
}

}  // namespace handloco
