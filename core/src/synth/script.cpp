// Scripted tracks (script.hpp).

#include "handloco/synth/script.hpp"

#include <string>

#include "handloco/synth/reference_hand.hpp"

namespace handloco::synth {
namespace {
constexpr std::int64_t kMs = 1'000'000;
}  // namespace

HandTrack scripted_track(Hand hand, bool main, const std::vector<ScriptStep>& steps) {
  HandTrack t;
  t.hand = hand;
  t.main = main;
  t.skeleton = reference_skeleton();
  t.sway_phase = {0.0f, 1.3f, 2.1f, 2.9f, 0.7f, 1.9f, 3.7f, 5.1f};
  for (const ScriptStep& st : steps) {
    Segment s;
    s.family = st.family;
    s.pose = canonical_pose(st.family);
    s.label = std::string(family_label(st.family, s.pose));
    s.start_ns = st.start_ms * kMs;
    s.transition_ns = st.transition_ms * kMs;
    s.end_ns = st.end_ms * kMs;
    s.motion = st.motion;
    s.wrist_from = st.from;
    s.wrist_to = st.to;
    t.segments.push_back(s);
  }
  return t;
}

}  // namespace handloco::synth
