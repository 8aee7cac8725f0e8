#version 460
// Bare capsule write: per character, read its joints and write one CapsuleInstance per bone
// (parent to joint); the kind's parent table is read from memory, the same index for every lane.
#extension GL_GOOGLE_include_directive : require
#include "include/baseline_bindings.glsl"

layout(constant_id = 0) const int kJoints = 21;

layout(set = 0, binding = 0, std430) readonly buffer Joints { vec4 joints[]; };
layout(set = 0, binding = 1, std430) writeonly buffer Capsules { CapsuleInstance capsules[]; };
layout(set = 0, binding = 2, std430) readonly buffer Parents { int parents[]; };  // per joint of the kind

void main() {
  uint c = gl_GlobalInvocationID.x;
  if (c >= push.counts.x) return;
  uint base = c * uint(kJoints);
  uint first = c * uint(kJoints - 1);
  uint color = packUnorm4x8(vec4(0.8, 0.6, 0.4, 1.0));
  for (int j = 1; j < kJoints; ++j) {
    CapsuleInstance bone;
    bone.a = joints[base + uint(parents[j])].xyz;
    bone.b = joints[base + uint(j)].xyz;
    bone.radius = 0.05;
    bone.color_rgba8 = color;
    bone.sphere_a = 0.0;
    bone.sphere_b = 0.06;
    bone.joint_color_rgba8 = color;
    bone.pad0 = 0u;
    capsules[first + uint(j - 1)] = bone;
  }
}
