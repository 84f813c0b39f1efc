#pragma once
// Scripted tracks: a hand's segments written out by hand (family, times,
// wrist motion) rather than drawn at random, each pose its family's canonical
// pose on the reference hand. The bundled demo (demo.hpp) is one; the tests
// script others (the home gesture's double fist, for one).

#include <cstdint>
#include <vector>

#include "handloco/synth/sequence.hpp"

namespace handloco::synth {

struct ScriptStep {
  Family family;
  std::int64_t start_ms, transition_ms, end_ms;
  WristMotion motion;
  Pose from, to;  // the wrist (right-hand form, stage space) at the hold's start and end
};

// The track of `hand` through `steps` (contiguous, in time order), on the
// reference skeleton with the demo's sway phases.
HandTrack scripted_track(Hand hand, bool main, const std::vector<ScriptStep>& steps);

}  // namespace handloco::synth
