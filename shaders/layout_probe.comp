#version 460
// Never dispatched: it declares one buffer of every struct in shared/gpu_types.h so that
// tests/shaders/layout_test.cpp can read the GLSL offsets back out of this shader's SPIR-V.
#extension GL_GOOGLE_include_directive : require
#include "shared/gpu_types.h"

layout(local_size_x = 1) in;
layout(set = 0, binding = 0, std140) uniform ProbeFrame { FrameUniforms probe_frame; };
layout(set = 0, binding = 1, std140) uniform ProbeMotion { MotionUniforms probe_motion; };
layout(set = 0, binding = 2, std430) buffer ProbeJoints { SkeletonJoint probe_joints[]; };
layout(set = 0, binding = 3, std430) buffer ProbeKinds { KindGpu probe_kinds[]; };
layout(set = 0, binding = 4, std430) buffer ProbeCharacters { CharacterGpu probe_characters[]; };
layout(set = 0, binding = 5, std430) buffer ProbeDrives { DriveGpu probe_drives[]; };
layout(set = 0, binding = 6, std430) buffer ProbeResults { DriveResultGpu probe_results[]; };
layout(set = 0, binding = 7, std430) buffer ProbeStats { StatsPartial probe_stats[]; };
layout(set = 0, binding = 8, std430) buffer ProbeCapsules { CapsuleInstance probe_capsules[]; };
layout(set = 0, binding = 9, std430) buffer ProbeDrawArgs { DrawArgs probe_draw_args[]; };
layout(set = 0, binding = 10, std430) buffer ProbeMeshVertices { MeshVertex probe_mesh_vertices[]; };
layout(set = 0, binding = 11, std430) buffer ProbeMeshJoints { MeshJoint probe_mesh_joints[]; };
layout(set = 0, binding = 12, std430) buffer ProbeMeshDrawArgs { MeshDrawArgs probe_mesh_draw_args[]; };

void main() {
  // Touch every block so no compiler may drop one.
  probe_joints[0].parent = int(probe_frame.counts.x) + int(probe_motion.curve_info.x);
  probe_kinds[0].joints.x = uint(probe_joints[0].parent);
  probe_characters[0].speed = float(probe_kinds[0].joints.x);
  probe_drives[0].height_scale = probe_characters[0].speed;
  probe_results[0].error = probe_drives[0].height_scale;
  probe_stats[0].values.x = probe_results[0].error;
  probe_capsules[0].radius = probe_stats[0].values.x;
  probe_draw_args[0].index_count = uint(probe_capsules[0].radius);
  probe_mesh_vertices[0].joints = probe_draw_args[0].index_count;
  probe_mesh_joints[0].scale_joint = probe_mesh_vertices[0].joints;
  probe_mesh_draw_args[0].index_count = probe_mesh_joints[0].scale_joint;
}
