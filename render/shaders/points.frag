#version 460
// Writes the colour and the eye depth (what post.comp reads), depth-tested.
layout(location = 0) in vec4 v_colour;
layout(location = 1) in float v_depth;
layout(location = 0) out vec4 scene_colour;
layout(location = 1) out float scene_depth;

void main() {
  scene_colour = v_colour;
  scene_depth = v_depth;
}
