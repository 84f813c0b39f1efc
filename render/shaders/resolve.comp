#version 460
// Compute path, second pass: unpacks each pixel's 64-bit word into the scene colour and the
// eye depth images that the post pass (EDL, background) reads, the same images the
// POINT_LIST path renders into. An untouched word (all ones) is empty: depth 0.
#extension GL_EXT_shader_explicit_arithmetic_types_int64 : require
#include "frame.glsl"

layout(local_size_x = 16, local_size_y = 16) in;
layout(set = 0, binding = 3, std430) readonly buffer Target { uint64_t pixels[]; };
layout(set = 0, binding = 4, rgba8) uniform writeonly image2DArray scene_colour;
layout(set = 0, binding = 5, r32f) uniform writeonly image2DArray scene_depth;

void main() {
  const uvec3 p = gl_GlobalInvocationID;
  if (p.x >= frame.size.x || p.y >= frame.size.y || p.z >= frame.size.z) return;
  const uint64_t word = pixels[(p.z * frame.size.y + p.y) * frame.size.x + p.x];
  const ivec3 at = ivec3(p);
  if (word == 0xFFFFFFFFFFFFFFFFul) {
    imageStore(scene_colour, at, vec4(0.0));
    imageStore(scene_depth, at, vec4(0.0));
  } else {
    imageStore(scene_colour, at, unpackUnorm4x8(uint(word & 0xFFFFFFFFul)));
    imageStore(scene_depth, at, vec4(uintBitsToFloat(uint(word >> 32))));
  }
}
