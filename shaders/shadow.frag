#version 460
// Darkens the ground most at the centre, fading to nothing at the rim (alpha blended).
layout(location = 0) in vec2 in_local;
layout(location = 0) out vec4 out_color;

void main() {
  float r = length(in_local);
  if (r >= 1.0) discard;
  out_color = vec4(0.0, 0.0, 0.0, 0.55 * (1.0 - smoothstep(0.25, 1.0, r)));
}
