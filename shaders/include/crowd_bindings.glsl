// Descriptor set 0 of the crowd frame and the per-character arrays reached by device address,
// as seen from GLSL (C++ side: engine/crowd_renderer.cpp).
#ifndef CROWD_BINDINGS_GLSL
#define CROWD_BINDINGS_GLSL
#extension GL_EXT_buffer_reference : require
#extension GL_EXT_buffer_reference_uvec2 : require
#include "shared/gpu_types.h"

layout(set = 0, binding = CROWD_BINDING_FRAME, std140) uniform FrameBlock { FrameUniforms frame; };

// The per-character arrays (types only: no descriptors, so any stage may use them).
layout(buffer_reference, std430, buffer_reference_align = 16) buffer CapsuleArray { CapsuleInstance capsules[]; };
layout(buffer_reference, std430, buffer_reference_align = 16) readonly buffer CharacterArray { CharacterGpu characters[]; };
layout(buffer_reference, std430, buffer_reference_align = 4) readonly buffer FloatArray { float values[]; };
layout(buffer_reference, std430, buffer_reference_align = 16) readonly buffer DriveArray { DriveGpu drives[]; };
layout(buffer_reference, std430, buffer_reference_align = 16) buffer Vec4Array { vec4 values[]; };
layout(buffer_reference, std430, buffer_reference_align = 16) writeonly buffer DriveResultArray { DriveResultGpu results[]; };
layout(buffer_reference, std430, buffer_reference_align = 16) readonly buffer MeshVertexArray { MeshVertex vertices[]; };
layout(buffer_reference, std430, buffer_reference_align = 16) readonly buffer MeshJointArray { MeshJoint joints[]; };

#ifdef CROWD_NEED_CROWD
layout(set = 0, binding = CROWD_BINDING_MOTION, std140) uniform MotionBlock { MotionUniforms motion; };
layout(set = 0, binding = CROWD_BINDING_SKELETON, std430) readonly buffer SkeletonBlock { SkeletonJoint skeleton[]; };
layout(set = 0, binding = CROWD_BINDING_KINDS, std430) readonly buffer KindBlock { KindGpu kinds[]; };
layout(set = 0, binding = CROWD_BINDING_CHAIN_JOINTS, std430) readonly buffer ChainJointBlock { uint chain_joints[]; };
layout(set = 0, binding = CROWD_BINDING_CURVE, std430) readonly buffer CurveBlock { vec4 curve_vertices[]; };
layout(set = 0, binding = CROWD_BINDING_STATS, std430) writeonly buffer StatsBlock { StatsPartial stats[]; };

#endif

layout(buffer_reference, std430, buffer_reference_align = 16) buffer MeshDrawArgsArray { MeshDrawArgs draws[]; };
layout(buffer_reference, std430, buffer_reference_align = 4) buffer UintArray { uint values[]; };

#ifdef CROWD_WRITE_DRAW_ARGS
layout(set = 0, binding = CROWD_BINDING_DRAW_ARGS, std430) buffer DrawArgsBlock { DrawArgs draw_args; };
#endif
#ifdef CROWD_READ_DRAW_ARGS
layout(set = 0, binding = CROWD_BINDING_DRAW_ARGS, std430) readonly buffer DrawArgsBlock { DrawArgs draw_args; };
#endif

#endif
