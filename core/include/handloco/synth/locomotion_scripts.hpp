#pragma once
// Scripted sessions for the locomotion aids that need a map (teleport and
// ground following, docs/locomotion.md): the right hand alone, on the
// reference hand, the head still at standing height over the stage's floor
// (y = 0), the view starting at identity, so the world's floor at y = 0 is
// under the operator's feet. `handloco synth --script NAME` writes them.
//
//   teleport   rest 1 s; point at the floor aim_distance_m ahead (the wrist
//              pitched so the index's ray meets y = 0 there) and hold it 2 s;
//              squeeze a 250 ms fist; rest to the end (5 s). With hops > 1,
//              the hops follow each other faster: point 1.6 s, squeeze 250 ms,
//              rest 0.75 s (2.6 s a hop), and 1 s of rest at the end.
//   ramp-walk  `strokes` fist strokes forward (each 0.35 m in 0.9 s, the hand
//              also rising 6 cm, which ground following must ignore), the
//              hand reopened and brought back between them (0.6 s).

#include <cstdint>
#include <optional>
#include <string_view>

#include "handloco/synth/sequence.hpp"

namespace handloco::synth {

Sequence teleport_sequence(double rate_hz, double aim_distance_m = 4.0, int hops = 1);
Sequence ramp_walk_sequence(double rate_hz, int strokes = 16);

enum class LocomotionScript : std::uint8_t { Teleport, RampWalk };
std::string_view locomotion_script_name(LocomotionScript script);  // "teleport", "ramp-walk"
std::optional<LocomotionScript> locomotion_script_from_name(std::string_view name);
Sequence locomotion_script(LocomotionScript script, double rate_hz);

}  // namespace handloco::synth
