#pragma once
// The scripted demo session bundled as assets/captures/demo.capture.csv:
// about 30 s, both hands. The right (locomotion) hand: rest, fist and move the
// hand (translation), release, point and turn the wrist (rotation), release
// (the tracker loses the hand for 0.3 s), then eight hard negatives that must
// not move the view (v, l, thumbs-up, horns, pinch, three, half-curl, shaka),
// and rest. The left hand rests and changes between unknown poses.
// Every pose is its family's canonical pose on the reference hand; only the
// tracker noise (seed kDemoNoiseSeed) is random. docs/synthesizer.md lists
// the script with its exact onsets.

#include <cstdint>

#include "handloco/synth/sequence.hpp"

namespace handloco::synth {

inline constexpr std::uint64_t kDemoNoiseSeed = 30;
inline constexpr double kDemoDurationS = 30.0;

Sequence demo_sequence(double rate_hz);

}  // namespace handloco::synth
