// The post pass (post.comp, post_words.comp): background where nothing was drawn, and
// optional eye-dome lighting (Boucheny 2009, as Potree does it): a pixel darkens by how far
// it lies behind its neighbours in log2 depth, which brings out shape in a cloud that has
// no normals.
//
// The scene comes from the POINT_LIST path's colour + eye-depth images, or, with
// FROM_WORDS, straight from the compute rasterizer's 64-bit words (depth << 32 | RGBA8).
// Reading the words here replaces a separate resolve pass that unpacked them into those
// images: on lavapipe its two image stores per pixel cost ~15 ms a 1280 x 720 frame, the
// bulk of the compute path's fixed cost; the result is bit-identical (RGBA8 round-trips).
#include "frame.glsl"

layout(local_size_x = 16, local_size_y = 16) in;
layout(set = 0, binding = 6, rgba8) uniform writeonly image2DArray output_image;

#ifdef FROM_WORDS
// A word as two 32-bit halves (little-endian: x = RGBA8, y = depth bits): plain 32-bit loads,
// no 64-bit arithmetic per pixel.
layout(set = 0, binding = 3, std430) readonly buffer Target { uvec2 words[]; };
uvec2 word_at(ivec3 q) { return words[(uint(q.z) * frame.size.y + uint(q.y)) * frame.size.x + uint(q.x)]; }
// An untouched word (all ones, the clear value; a NaN as a depth) is empty: depth 0.
float depth_of(uvec2 w) { return w.y == 0xFFFFFFFFu ? 0.0 : uintBitsToFloat(w.y); }
float scene_depth_at(ivec3 q) { return depth_of(word_at(q)); }
void scene_at(ivec3 q, out vec3 colour, out float depth) {
  const uvec2 w = word_at(q);
  colour = unpackUnorm4x8(w.x).rgb;
  depth = depth_of(w);
}
#else
layout(set = 0, binding = 4, rgba8) uniform readonly image2DArray scene_colour;
layout(set = 0, binding = 5, r32f) uniform readonly image2DArray scene_depth;
float scene_depth_at(ivec3 q) { return imageLoad(scene_depth, q).r; }
void scene_at(ivec3 q, out vec3 colour, out float depth) {
  depth = imageLoad(scene_depth, q).r;
  colour = depth > 0.0 ? imageLoad(scene_colour, q).rgb : vec3(0.0);
}
#endif

const vec2 kNeighbours[8] = vec2[](vec2(1, 0), vec2(0.7071, 0.7071), vec2(0, 1), vec2(-0.7071, 0.7071),
                                   vec2(-1, 0), vec2(-0.7071, -0.7071), vec2(0, -1), vec2(0.7071, -0.7071));

void main() {
  const uvec3 p = gl_GlobalInvocationID;
  if (p.x >= frame.size.x || p.y >= frame.size.y || p.z >= frame.size.z) return;
  const ivec3 at = ivec3(p);
  vec3 colour;
  float depth;
  scene_at(at, colour, depth);
  if (depth <= 0.0) {
    imageStore(output_image, at, vec4(frame.background.rgb, 1.0));
    return;
  }
  if (frame.post.x > 0.0) {
    const float log_depth = log2(depth);
    const ivec2 last = ivec2(frame.size.xy) - 1;
    float sum = 0.0;
    for (int i = 0; i < 8; ++i) {
      const ivec2 q = clamp(at.xy + ivec2(round(kNeighbours[i] * frame.post.y)), ivec2(0), last);
      const float neighbour = scene_depth_at(ivec3(q, at.z));
      if (neighbour > 0.0) sum += max(0.0, log_depth - log2(neighbour));
    }
    colour *= exp(-sum / 8.0 * 300.0 * frame.post.x);
  }
  imageStore(output_image, at, vec4(colour, 1.0));
}
