#version 460
// Bare analytic two-bone solve: per chain, read root, middle and effector joints and the target
// (w: pole side), solve in the plane of the pole, write the three joints and the error.
#extension GL_GOOGLE_include_directive : require
#include "include/baseline_bindings.glsl"

layout(set = 0, binding = 0, std430) readonly buffer Chains { vec4 chains[]; };   // per chain: root, middle, end, target
layout(set = 0, binding = 1, std430) writeonly buffer Solved { vec4 solved[]; };  // per chain: root, middle, end, error

void main() {
  uint i = gl_GlobalInvocationID.x;
  if (i >= push.counts.x) return;
  vec3 a = chains[4u * i].xyz, b = chains[4u * i + 1u].xyz, c = chains[4u * i + 2u].xyz;
  vec4 t = chains[4u * i + 3u];
  float l1 = length(b - a), l2 = length(c - b);
  vec3 to_target = t.xyz - a;
  float d = clamp(length(to_target), abs(l1 - l2) + 1e-6, l1 + l2 - 1e-6);
  vec3 axis = to_target / max(length(to_target), 1e-9);
  vec3 pole = normalize(cross(axis, vec3(0.0, 0.0, t.w >= 0.0 ? 1.0 : -1.0)) + vec3(1e-7));
  float cos_a = clamp((l1 * l1 + d * d - l2 * l2) / (2.0 * l1 * d), -1.0, 1.0);
  vec3 middle = a + l1 * (axis * cos_a + pole * sqrt(max(0.0, 1.0 - cos_a * cos_a)));
  vec3 end = middle + l2 * normalize(a + axis * d - middle);
  solved[4u * i] = vec4(a, 1.0);
  solved[4u * i + 1u] = vec4(middle, 1.0);
  solved[4u * i + 2u] = vec4(end, 1.0);
  solved[4u * i + 3u] = vec4(length(end - t.xyz), 0.0, 0.0, 0.0);
}
