#version 460
// Shading of the naive mesh baseline: the product's matte light on the prism's normal.
#extension GL_GOOGLE_include_directive : require
#include "include/crowd_bindings.glsl"
#include "include/lighting.glsl"

layout(location = 0) in vec3 in_normal;
layout(location = 1) flat in uint in_color;
layout(location = 0) out vec4 out_color;

void main() {
  vec3 albedo = unpackUnorm4x8(in_color).rgb;
  out_color = vec4(tone_map(shade_matte(albedo, normalize(in_normal), 1.0)), 1.0);
}
