#version 460
// POINT_LIST path (baseline, and the fallback without 64-bit atomics): one vertex per point,
// gl_PointSize from the same perspective size as the compute path; multiview picks the eye.
#extension GL_EXT_multiview : require
#include "frame.glsl"

layout(location = 0) in vec3 position;
layout(location = 1) in vec4 colour;
layout(location = 0) out vec4 v_colour;
layout(location = 1) out float v_depth;

void main() {
  const View view = frame.views[gl_ViewIndex];
  const vec4 eye = view.eye_from_world * vec4(position, 1.0);
  gl_Position = view.clip_from_eye * eye;
  v_depth = -eye.z;
  gl_PointSize = point_diameter(max(v_depth, 1e-6));
  v_colour = colour;
}
