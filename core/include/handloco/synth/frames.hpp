#pragma once
// Independent frames: every row a fresh hand (size, family, articulation,
// arm pose, head, noise), for training and test sets.

#include <cstdint>
#include <vector>

#include "handloco/synth/gestures.hpp"
#include "handloco/synth/output.hpp"
#include "handloco/synth/skeleton.hpp"
#include "handloco/synth/tracker_noise.hpp"

namespace handloco::synth {

struct FrameSynthOptions {
  std::uint64_t seed = 1;
  std::int64_t frames = 1000;  // rows = frames x hands
  double rate_hz = 90.0;       // only spaces the timestamps
  std::vector<Hand> hands = {Hand::Left, Hand::Right};
  FamilyMix mix = FamilyMix::all();
  SizeVariation size;
  TrackerNoise noise;  // white: frames are independent; no dropouts
};

// Rows in time order; within a frame, hands in options.hands order. Throws
// std::invalid_argument for options it cannot honour.
void synthesize_frames(const FrameSynthOptions& options, const RowSink& sink);

}  // namespace handloco::synth
