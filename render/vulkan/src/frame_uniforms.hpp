#pragma once
// The C++ side of render/shaders/frame.glsl's uniform block (std140: every member is a
// vec4 or mat4, so the layout is the plain struct's). Keep the two in step.

#include <Eigen/Core>
#include <cstdint>
#include <cstring>

namespace handloco::vulkan::detail {

struct FrameUniforms {
  struct View {
    float eye_from_world[16];  // column-major, as GLSL's mat4 and Eigen's default
    float clip_from_eye[16];
  };
  View views[2];
  float point[4];       // focal length px, world radius m, min diameter px, max diameter px
  std::uint32_t size[4];  // width, height, layers, point count
  float post[4];        // EDL strength (0 = off), EDL radius px, vignette strength, joint diameter px
  float background[4];  // rgb 0..1
  float effects[4];     // fade 0..1, unused
};
static_assert(sizeof(FrameUniforms) == 2 * 128 + 5 * 16, "std140 layout of frame.glsl's Frame block");

inline void store(float (&out)[16], const Eigen::Matrix4f& m) { std::memcpy(out, m.data(), sizeof(out)); }

}  // namespace handloco::vulkan::detail
