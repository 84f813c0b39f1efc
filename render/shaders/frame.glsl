// The per-frame uniforms every pass reads (FrameUniforms in render/vulkan/src/frame_uniforms.hpp;
// std140, keep the two in step).
struct View {
  mat4 eye_from_world;
  mat4 clip_from_eye;
};

layout(set = 0, binding = 0, std140) uniform Frame {
  View views[2];     // one per layer (multiview view index); layer 0 = left eye in stereo
  vec4 point;        // x: vertical focal length (px), y: world point radius (m), z, w: min, max diameter (px)
  uvec4 size;        // x: width, y: height, z: layers, w: point count
  vec4 post;         // x: EDL strength (0: off), y: EDL radius (px), z: vignette strength, w: hand joint diameter (px)
  vec4 background;   // rgb 0..1
  vec4 effects;      // x: fade, 0..1 (a teleport's blink: the whole frame toward black)
} frame;

// Perspective point size: a sphere of radius point.y metres at this eye depth, in pixels, clamped.
float point_diameter(float depth) {
  return clamp(2.0 * frame.point.y * frame.point.x / depth, frame.point.z, frame.point.w);
}
