#version 460
// Both paths, after the points: background where nothing was drawn, and optional eye-dome
// lighting (Boucheny 2009, as Potree does it): a pixel darkens by how far it lies behind its
// neighbours in log2 depth, which brings out shape in a cloud that has no normals.
#include "frame.glsl"

layout(local_size_x = 16, local_size_y = 16) in;
layout(set = 0, binding = 4, rgba8) uniform readonly image2DArray scene_colour;
layout(set = 0, binding = 5, r32f) uniform readonly image2DArray scene_depth;
layout(set = 0, binding = 6, rgba8) uniform writeonly image2DArray output_image;

const vec2 kNeighbours[8] = vec2[](vec2(1, 0), vec2(0.7071, 0.7071), vec2(0, 1), vec2(-0.7071, 0.7071),
                                   vec2(-1, 0), vec2(-0.7071, -0.7071), vec2(0, -1), vec2(0.7071, -0.7071));

void main() {
  const uvec3 p = gl_GlobalInvocationID;
  if (p.x >= frame.size.x || p.y >= frame.size.y || p.z >= frame.size.z) return;
  const ivec3 at = ivec3(p);
  const float depth = imageLoad(scene_depth, at).r;
  if (depth <= 0.0) {
    imageStore(output_image, at, vec4(frame.background.rgb, 1.0));
    return;
  }
  vec3 colour = imageLoad(scene_colour, at).rgb;
  if (frame.post.x > 0.0) {
    const float log_depth = log2(depth);
    const ivec2 last = ivec2(frame.size.xy) - 1;
    float sum = 0.0;
    for (int i = 0; i < 8; ++i) {
      const ivec2 q = clamp(at.xy + ivec2(round(kNeighbours[i] * frame.post.y)), ivec2(0), last);
      const float neighbour = imageLoad(scene_depth, ivec3(q, at.z)).r;
      if (neighbour > 0.0) sum += max(0.0, log_depth - log2(neighbour));
    }
    colour *= exp(-sum / 8.0 * 300.0 * frame.post.x);
  }
  imageStore(output_image, at, vec4(colour, 1.0));
}
