#version 460
// Bare rest-pose forward kinematics: per character, each joint is its parent's position plus its
// rest offset times its bone scale. The skeleton (parents and offsets) is specialised into the
// kernel, so positions stay in registers; per joint, one scale is read and one position written.
// The product's rest pose does this and also reads the kind's joint table from memory.
#extension GL_GOOGLE_include_directive : require
#include "include/baseline_bindings.glsl"

layout(constant_id = 0) const int kJoints = 21;
// Parents of joints 1…31 (joint 0 is the root); offsets come from the uniform block below.
layout(constant_id = 1) const int P1 = 0;
layout(constant_id = 2) const int P2 = 0;
layout(constant_id = 3) const int P3 = 0;
layout(constant_id = 4) const int P4 = 0;
layout(constant_id = 5) const int P5 = 0;
layout(constant_id = 6) const int P6 = 0;
layout(constant_id = 7) const int P7 = 0;
layout(constant_id = 8) const int P8 = 0;
layout(constant_id = 9) const int P9 = 0;
layout(constant_id = 10) const int P10 = 0;
layout(constant_id = 11) const int P11 = 0;
layout(constant_id = 12) const int P12 = 0;
layout(constant_id = 13) const int P13 = 0;
layout(constant_id = 14) const int P14 = 0;
layout(constant_id = 15) const int P15 = 0;
layout(constant_id = 16) const int P16 = 0;
layout(constant_id = 17) const int P17 = 0;
layout(constant_id = 18) const int P18 = 0;
layout(constant_id = 19) const int P19 = 0;
layout(constant_id = 20) const int P20 = 0;
layout(constant_id = 21) const int P21 = 0;
layout(constant_id = 22) const int P22 = 0;
layout(constant_id = 23) const int P23 = 0;
layout(constant_id = 24) const int P24 = 0;
layout(constant_id = 25) const int P25 = 0;
layout(constant_id = 26) const int P26 = 0;
layout(constant_id = 27) const int P27 = 0;
layout(constant_id = 28) const int P28 = 0;
layout(constant_id = 29) const int P29 = 0;
layout(constant_id = 30) const int P30 = 0;
layout(constant_id = 31) const int P31 = 0;

layout(set = 0, binding = 0, std430) readonly buffer Roots { vec4 roots[]; };         // xyz position, w yaw
layout(set = 0, binding = 1, std430) writeonly buffer Joints { vec4 joints[]; };      // per character, kJoints
layout(set = 0, binding = 2, std430) readonly buffer Scales { float scales[]; };      // per character, kJoints
layout(set = 0, binding = 3, std140) uniform Offsets { vec4 offsets[32]; };           // rest offsets, scale 1

void main() {
  uint c = gl_GlobalInvocationID.x;
  if (c >= push.counts.x) return;
  vec4 root = roots[c];
  float cy = cos(root.w), sy = sin(root.w);
  uint base = c * uint(kJoints);
  // A local array of specialisation constants: constant once the pipeline is specialised.
  int kParents[32] = int[32](-1, P1, P2, P3, P4, P5, P6, P7, P8, P9, P10, P11, P12, P13, P14, P15, P16, P17, P18,
                                   P19, P20, P21, P22, P23, P24, P25, P26, P27, P28, P29, P30, P31);
  vec3 p[32];
  for (int j = 0; j < kJoints; ++j) {
    vec3 offset = offsets[j].xyz * scales[base + uint(j)];
    p[j] = j == 0 ? offset : p[kParents[j]] + offset;
    joints[base + uint(j)] = vec4(root.xyz + vec3(cy * p[j].x + sy * p[j].z, p[j].y, -sy * p[j].x + cy * p[j].z), 1.0);
  }
}
