#version 460
// One triangle covering the screen; passes normalised device coordinates on.
layout(location = 0) out vec2 v_ndc;

void main() {
  const vec2 ndc = vec2(float((gl_VertexIndex << 1) & 2), float(gl_VertexIndex & 2)) * 2.0 - 1.0;
  v_ndc = ndc;
  gl_Position = vec4(ndc, 0.0, 1.0);
}
