#version 460
// Comfort vignette: darkens toward the edges by `strength` (0..1) so that motion in the
// periphery, where vection is strongest, is dimmed. Blended as destination * factor: the
// centre (radius < 0.45 of the half-diagonal) keeps its colour exactly. A teleport's blink
// (effects.x, 0..1) dims the whole frame on top of it: black at 1.
#include "frame.glsl"

layout(location = 0) in vec2 v_ndc;
layout(location = 0) out vec4 factor;

void main() {
  const float r = length(v_ndc) * 0.70710678;  // 0 at the centre, 1 in the corners
  const float f = (1.0 - frame.effects.x) * (1.0 - frame.post.z * smoothstep(0.45, 1.0, r));
  factor = vec4(f, f, f, 1.0);
}
