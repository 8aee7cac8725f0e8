// Every struct the GPU reads or writes, declared once for both C++ and GLSL.
//
// Layout rules (std430 for storage buffers, and only vec4/mat4/uvec4 members in uniform blocks so
// std140 gives the same offsets): every vec3/vec4/mat4 member is 16-byte aligned on the C++ side
// via CROWD_ALIGN16; a vec3 may be followed by one 4-byte scalar that shares its 16-byte slot.
// No vec3 arrays. tests/shaders/layout_test.cpp checks every offset below against the SPIR-V.
//
// Units: metres, radians; right-handed, +Y up. "view" space is the camera's (looking down -Z).
#ifndef CROWD_SHADERS_SHARED_GPU_TYPES_H
#define CROWD_SHADERS_SHARED_GPU_TYPES_H

#ifdef __cplusplus
#include <cstdint>
#include <glm/glm.hpp>
namespace crowd::gpu {
using vec3 = glm::vec3;
using vec4 = glm::vec4;
using mat4 = glm::mat4;
using uvec2 = glm::uvec2;
using uvec4 = glm::uvec4;
using uint = std::uint32_t;
#define CROWD_ALIGN16 alignas(16)
#define CROWD_ALIGN8 alignas(8)
#else
#define CROWD_ALIGN16
#define CROWD_ALIGN8
#endif

// Work-group width of crowd_pose.comp, and the characters each invocation poses one after the
// other (one per block of CROWD_POSE_GROUP_SIZE characters): on lavapipe an invocation of a large
// shader costs more than its work, and four characters an invocation took 10,000 humanoids from
// 13.7 to 11.6 ms (eight gained nothing more).
#define CROWD_POSE_GROUP_SIZE 64
#define CROWD_POSE_CHARACTERS_PER_INVOCATION 4
// Per-skeleton limits of the GPU crowd (private arrays of crowd_pose.comp).
#define CROWD_MAX_JOINTS 64
#define CROWD_MAX_CHAIN_BONES 16
// Specialisation constant ids of crowd_pose.comp: the longest driven chain, and whether any kind
// uses FABRIK, the drop reach mode, rotation tracking, a skinned mesh.
#define CROWD_SPEC_CHAIN_BONES 0
#define CROWD_SPEC_FABRIK 1
#define CROWD_SPEC_DROP 2
#define CROWD_SPEC_ROTATIONS 3
#define CROWD_SPEC_MESHES 4
#define CROWD_MAX_DRIVES 2  // a driven chain and its mirror

// Codes that cross the CPU-GPU boundary, defined once here for both sides.
// Chain solvers (KindDriveGpu::solver; retarget::ChainSolver resolved per kind).
#define CROWD_SOLVER_TWO_BONE 0u
#define CROWD_SOLVER_FABRIK 1u
// Reach modes (KindDriveGpu::reach_mode; retarget::ReachMode).
#define CROWD_REACH_CLAMP 0u
#define CROWD_REACH_DROP 1u
// Playback modes (MotionUniforms::curve_info.y; retarget::PlaybackMode with auto resolved).
#define CROWD_PLAYBACK_LOOP 1u
#define CROWD_PLAYBACK_PING_PONG 2u
#define CROWD_PLAYBACK_CLAMP 3u
// Joint limit kinds (SkeletonJoint::limit_kind; retarget::LimitKind).
#define CROWD_LIMIT_NONE 0u
#define CROWD_LIMIT_HINGE 1u
#define CROWD_LIMIT_CONE 2u
// IK outcomes (DriveResultGpu::status; retarget::IkStatus, in its order).
#define CROWD_IK_REACHED 0u
#define CROWD_IK_OUT_OF_REACH 1u
#define CROWD_IK_LIMITED 2u
#define CROWD_IK_ITERATION_CAP 3u
// KindDriveGpu::mirrored, KindGpu::flags.
#define CROWD_DRIVE_MIRRORED 1u
#define CROWD_KIND_TRACKS_ROTATIONS 2u
// Where `crowd bench` stops the compute pass to time its stages (FrameUniforms::counts.z).
#define CROWD_STAGE_FULL 0u       // everything
#define CROWD_STAGE_REST_POSE 1u  // load the character, pose its rest skeleton
#define CROWD_STAGE_MAPPING 2u    // + sample the curve, grid-map it, clamp to reach
#define CROWD_STAGE_IK 3u         // + solve the chains

// Descriptor bindings of the crowd frame (set 0); shared by compute and graphics pipelines. The
// per-character arrays, which grow with the crowd, are reached through buffer device addresses
// instead (FrameUniforms::addresses), so no single binding's range (128 MiB on lavapipe) caps
// the crowd: only memory does.
#define CROWD_BINDING_FRAME 0
#define CROWD_BINDING_MOTION 1
#define CROWD_BINDING_SKELETON 2
#define CROWD_BINDING_KINDS 3
#define CROWD_BINDING_CHAIN_JOINTS 4
#define CROWD_BINDING_CURVE 5
#define CROWD_BINDING_DRAW_ARGS 6
#define CROWD_BINDING_STATS 7

// Where the per-character arrays live: 64-bit device addresses as (low, high) pairs (a million
// characters' arrays outgrow the 128 MiB a bound storage buffer may span on lavapipe).
struct BufferAddresses {
  CROWD_ALIGN8 uvec2 characters;       // CharacterGpu per character
  CROWD_ALIGN8 uvec2 bone_scales;      // float per character joint
  CROWD_ALIGN8 uvec2 drives;           // DriveGpu per driven chain
  CROWD_ALIGN8 uvec2 joints_world;     // vec4 per character joint
  CROWD_ALIGN8 uvec2 drive_results;    // DriveResultGpu per driven chain
  CROWD_ALIGN8 uvec2 capsules;         // CapsuleInstance per drawn bone
  CROWD_ALIGN8 uvec2 joint_rotations;  // vec4 (quaternion xyzw) per character joint, if tracked
  CROWD_ALIGN8 uvec2 mesh_draw_args;   // MeshDrawArgs per skinned-mesh kind
  CROWD_ALIGN8 uvec2 mesh_instances;   // uint character index per drawn skinned-mesh instance
  CROWD_ALIGN8 uvec2 mesh_vertices;    // MeshVertex
  CROWD_ALIGN8 uvec2 mesh_joints;      // MeshJoint per skeleton-table joint
  CROWD_ALIGN8 uvec2 unused;
};

// Per-frame constants (uniform buffer). vec4, mat4 and uvec4 members and a struct of uvec2 pairs
// (16-byte aligned, 16-byte multiple): std140 == std430 here.
struct FrameUniforms {
  CROWD_ALIGN16 mat4 view;            // world -> view
  CROWD_ALIGN16 mat4 projection;      // view -> clip (Vulkan: y down, depth 0..1)
  CROWD_ALIGN16 mat4 view_projection; // world -> clip
  CROWD_ALIGN16 vec4 frustum[6];      // world-space planes (xyz normal pointing inside, w offset)
  CROWD_ALIGN16 vec4 camera_position; // world, w: pixels per unit of tan(angle) (LOD: projected size)
  CROWD_ALIGN16 vec4 light_direction; // world, unit, pointing from the light; w = ambient strength
  CROWD_ALIGN16 vec4 light_color;     // linear RGB, w = intensity
  CROWD_ALIGN16 vec4 sky_color;       // linear RGB of the hemisphere light from above, w unused
  CROWD_ALIGN16 vec4 ground_color;    // linear RGB of the ground plane, w = ground half-size (m)
  CROWD_ALIGN16 vec4 grid_color;      // linear RGB of the grid lines, w = grid spacing (m)
  CROWD_ALIGN16 vec4 background;      // linear RGB the ground fades into at its edge, w unused
  CROWD_ALIGN16 vec4 time;            // x: scene time (s), yzw unused
  // Level-of-detail thresholds in pixels of projected bounding radius: x, y below which a
  // character is drawn coarse (its LOD bones), distant (one capsule); z at or above which a mesh
  // kind's character is skinned; w unused.
  CROWD_ALIGN16 vec4 lod;
  CROWD_ALIGN16 uvec4 counts;         // x characters, y motion on (0/1), z the stage the pass stops
                                      // after (CROWD_STAGE_*), w bones per draw instance
  CROWD_ALIGN16 BufferAddresses addresses;
};

// A motion surface (retarget/method/motion_surface.h) as the GPU reads it.
struct SurfaceGpu {
  CROWD_ALIGN16 vec4 origin;  // plane: p(0,0); w: kind (0 plane, 1 sphere)
  CROWD_ALIGN16 vec4 center;  // sphere: xyz centre, w radius (m)
  CROWD_ALIGN16 vec4 u_axis;  // w unused
  CROWD_ALIGN16 vec4 v_axis;  // w unused
};

// What every character shares about the ONE stored curve (uniform buffer).
struct MotionUniforms {
  CROWD_ALIGN16 SurfaceGpu source[2];  // the curve's surface: [0] as stored, [1] mirrored
  CROWD_ALIGN16 uvec4 curve_info;      // x vertex count, y playback mode (1 loop, 2 ping-pong,
                                       // 3 clamp; auto is resolved), zw unused
  CROWD_ALIGN16 vec4 timing;           // x first vertex time, y playback length (s), z closed
                                       // (0/1), w period (s)
  CROWD_ALIGN16 vec4 ik;               // x FABRIK tolerance (m), y iteration cap, zw unused
};

// One joint of one kind's skeleton (rest pose, scale 1). Joints of a kind are ordered so that a
// parent always precedes its children; parent indices count from the kind's first joint.
struct SkeletonJoint {
  CROWD_ALIGN16 vec3 rest_offset; // from the parent joint, in the parent's frame (m)
  float radius;                   // radius of the bone from the parent to this joint (m)
  int parent;                     // index of the parent joint within the kind, -1 for the root
  uint color_rgba8;               // 0: the character's tint; else this bone's own colour (linear RGBA8)
  float sphere_radius;            // radius of the sphere drawn at this joint (m); 0: none
  uint draws_parent_sphere;       // 1: this bone also draws its parent's sphere (the root's first bone)
  CROWD_ALIGN16 vec3 limit_axis;  // the joint's limit (retarget/ik/joint_limits.h), parent frame
  uint limit_kind;                // 0 none, 1 hinge, 2 cone
  float limit_min;                // rad (hinge)
  float limit_max;                // rad (hinge max; cone half-angle)
  uint lod_bone;                  // 1: the bone ending here is drawn at the coarse level of detail
  int coarse_parent;              // the coarse bone runs from this joint (the nearest ancestor the
                                  // coarse level keeps) to this one
  uint sphere_color_rgba8;        // 0: the joint's sphere is shaded like its bone; else its own
                                  // colour (a marker, linear RGBA8)
  uint pad0;
  uint pad1;
  uint pad2;
};

// One driven chain of a kind (a kind drives up to CROWD_MAX_DRIVES: a chain and its mirror).
struct KindDriveGpu {
  CROWD_ALIGN16 vec4 pole;         // the chain's pole (character frame), w unused
  // The source grid the curve is meshed with for this kind's target (its cells): xy (u0, v0), zw
  // the cell size (Δu, Δv) on the (mirrored) curve's surface.
  CROWD_ALIGN16 vec4 source_grid;
  uint chain_first;                // first entry in the chain-joint table
  uint chain_bones;
  uint solver;                     // CROWD_SOLVER_*
  uint mirrored;                   // CROWD_DRIVE_MIRRORED or 0
  uint grid_columns;               // of the source grid
  uint grid_rows;
  uint reach_mode;                 // CROWD_REACH_* (clamp also after a fit)
  uint pad0;
};

// One kind of character: where its joints and chains are.
struct KindGpu {
  CROWD_ALIGN16 uvec4 joints;     // x first joint in the skeleton table, y joint count, z drive
                                  // count, w bones drawn at the coarse level of detail
  CROWD_ALIGN16 vec4 silhouette;  // the distant level of detail, one capsule at scale 1: x bottom
                                  // and y top of its axis above the root (m), z radius, w unused
  uint flags;                     // CROWD_KIND_TRACKS_ROTATIONS: a joint hangs off a chain joint
                                  // without being in the chain, or a skinned mesh follows every
                                  // joint, so the pass tracks rotations
  uint mesh;                      // 1 + the kind's skinned mesh (its MeshDrawArgs), drawn for
                                  // characters at the near level of detail; 0: capsules only
  uint pad0;
  uint pad1;
  CROWD_ALIGN16 KindDriveGpu drives[CROWD_MAX_DRIVES];
};

// One character: where it stands, how it looks, where its data lives.
struct CharacterGpu {
  CROWD_ALIGN16 vec3 position;      // root on the ground (world, m)
  float yaw;                        // heading about +Y (rad)
  CROWD_ALIGN16 vec3 tint;          // linear RGB
  float phase;                      // s of curve time added
  CROWD_ALIGN16 vec3 bounds_center; // culling sphere around every pose the character can take:
  float bounds_radius;              // character frame (m)
  uint kind;
  uint first_joint;                 // into the bone-scale and world-joint arrays
  uint first_drive;                 // into the drive and drive-result arrays
  float speed;                      // curve seconds per second
};

// One driven chain of one character, everything make_character_retarget fixed once
// (retarget/method/character_retarget.h), in the character's chain-root frame.
struct DriveGpu {
  CROWD_ALIGN16 vec3 chain_root;   // character frame (m)
  float height_scale;              // the bone-length ratio
  CROWD_ALIGN16 SurfaceGpu target; // the character's motion surface
  CROWD_ALIGN16 vec4 target_grid;  // xy (u0, v0), zw cell size
  CROWD_ALIGN16 vec4 reach;        // x min, y max reach (m), z the sector's largest and w its least
                                   // angle from its axis (rad; π and 0: all directions;
                                   // retarget/method/reach.h)
  CROWD_ALIGN16 vec4 reach_axis;   // xyz the sector's unit axis (chain-root frame), w unused
};

// What the compute pass reports per drive: for stats, dumps and the parity tests.
struct DriveResultGpu {
  CROWD_ALIGN16 vec3 target_world; // after the reach clamp (m)
  float error;                     // effector to target (m)
  uint clamped;                    // 1: the reach clamp moved the target
  uint status;                     // IkStatus (0 reached, 1 out of reach, 2 limited, 3 cap)
  uint iterations;
  uint flags;                      // bits 0-1 the curve point's mapping case (0 node, 1 grid line,
                                   // 2 cell); bit 2: dropped (the target held is the last reachable)
};

#define CROWD_DRIVE_CASE_MASK 3u
#define CROWD_DRIVE_DROPPED 4u

// Per subgroup of crowd_pose.comp (character block × subgroups per block + subgroup), summed by the
// host in index order: values x Σ effector error (m), y max error, z clamped drives, w drives;
// counts x dropped drives, y missed drives (the effector ends farther than the tolerance from
// its target), z characters with a non-finite joint, target or error, w the lowest such
// character's index (exact in a float below 2^24 characters), -1 when none.
struct StatsPartial {
  CROWD_ALIGN16 vec4 values;
  CROWD_ALIGN16 vec4 counts;
};

// A bone to draw: the capsule a-b (the segment swept by a sphere of `radius`), plus the joint
// spheres at its ends (radius 0: none). Joint spheres ride on bones instead of being primitives of
// their own: one quad per bone halves the vertices, which bound lavapipe (LAVAPIPE.md).
struct CapsuleInstance {
  CROWD_ALIGN16 vec3 a;
  float radius;
  CROWD_ALIGN16 vec3 b;
  uint color_rgba8;   // linear RGBA8, packUnorm4x8 order (r in the low byte)
  float sphere_a;     // radius of the joint sphere at a (m); only the root's first bone has one
  float sphere_b;     // radius of the joint sphere at b (m)
  uint joint_color_rgba8; // colour of the joint spheres
  uint pad0;
};

// vkCmdDrawIndexedIndirect arguments, followed by counters the compute pass fills.
struct DrawArgs {
  uint index_count;
  uint instance_count;
  uint first_index;
  int vertex_offset;
  uint first_instance;
  uint visible_characters; // characters that passed the frustum test
  uint capsule_count;      // bones written this frame
  uint coarse_characters;  // visible characters drawn at the coarse level of detail
  uint distant_characters; // visible characters drawn as one capsule (the distant level)
  uint skinned_characters; // visible characters drawn as their skinned mesh (the near level)
  uint pad1;
  uint pad2;
};

// One vertex of a skinned mesh (assets/gltf_character.h) in its kind's rest pose at scale 1,
// character frame. A vertex follows up to four joints: p_j + R_j · (s_j · (v − rest_j)), blended by
// its weights (linear blend skinning; R_j the joint's rotation from rest, s_j its bone scale).
struct MeshVertex {
  CROWD_ALIGN16 vec3 position;  // m
  float u;                      // texture coordinates
  CROWD_ALIGN16 vec3 normal;
  float v;
  CROWD_ALIGN16 vec4 color;     // linear RGBA, the material's base colour
  CROWD_ALIGN16 vec4 weights;   // sum 1
  uint joints;                  // four joint indices within the kind, 8 bits each (x in the low byte)
  uint pad0;
  uint pad1;
  uint pad2;
};

// Per joint of the skeleton table (SkeletonJoint's index): where the joint stands at rest and
// scale 1 (character frame), and which joint's bone scale scales the skin around it (the bone
// leaving it, so an upper arm's skin grows with the upper arm).
struct MeshJoint {
  CROWD_ALIGN16 vec3 rest_position;
  uint scale_joint;  // within the kind
};

// One skinned mesh kind's draws: vkCmdDrawIndexedIndirect arguments for the mesh, then
// vkCmdDrawIndirect arguments for the characters' ground shadows (at byte 20), filled by the
// compute pass (instance counts) from what the host resets every frame. Both first instances
// stay 0 (a non-zero one needs the drawIndirectFirstInstance feature): the kind's range of the
// instance array starts at instance_base, which the draws also get as a push constant.
struct MeshDrawArgs {
  uint index_count;
  uint instance_count;
  uint first_index;
  int vertex_offset;
  uint first_instance;         // 0
  uint shadow_vertex_count;    // 6: one ground quad
  uint shadow_instance_count;
  uint shadow_first_vertex;
  uint shadow_first_instance;  // 0
  uint instance_base;          // this kind's first slot in the mesh-instance array
  uint pad1;
  uint pad2;
};

#define CROWD_MESH_DRAW_ARGS_SHADOW_OFFSET 20

// One vertex of the overlay line list (engine/overlay_lines.h), two per segment.
struct LineVertex {
  CROWD_ALIGN16 vec4 position;  // world, w unused
  CROWD_ALIGN16 vec4 color;     // linear RGB, a unused
};

#ifdef __cplusplus
}  // namespace crowd::gpu
#endif
#undef CROWD_ALIGN16
#undef CROWD_ALIGN8
#endif  // CROWD_SHADERS_SHARED_GPU_TYPES_H
