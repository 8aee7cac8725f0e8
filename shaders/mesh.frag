#version 460
// A skinned mesh's surface: its base colour (texture × material × the character's tint), lit as
// the capsules and the ground are (include/lighting.glsl).
#extension GL_GOOGLE_include_directive : require
#include "include/crowd_bindings.glsl"
#include "include/lighting.glsl"

layout(set = 1, binding = 0) uniform sampler2D base_color;

layout(location = 0) in vec3 in_normal;
layout(location = 1) in vec2 in_uv;
layout(location = 2) in vec4 in_color;
layout(location = 3) in vec3 in_world;
layout(location = 0) out vec4 out_color;

void main() {
  vec3 n = normalize(in_normal);
  vec3 to_eye = normalize(frame.camera_position.xyz - in_world);
  if (!gl_FrontFacing) n = -n;  // thin parts (cloth, a flat texture card) are lit from the side seen
  vec3 albedo = texture(base_color, in_uv).rgb * in_color.rgb;
  out_color = vec4(shade(albedo, n, to_eye, 1.0), 1.0);
}
