#version 460
// The crowd frame's compute pass, one invocation per CROWD_POSE_CHARACTERS_PER_INVOCATION characters (paper II.B steps 4–7 and II.B.3
// on the GPU; the CPU reference is retarget/method/crowd_motion.h):
//   1. rest pose of the character's kind with its bone scales (character frame);
//   2. per driven chain: sample the ONE stored curve at the character's time, map it through
//      the kind's grid onto the character's target surface, clamp it to the chain's reach (or
//      hold the last reachable target), solve the chain (two-bone or FABRIK with limits), and
//      record target, error, mapping case and reach outcome;
//   3. forward kinematics around the solved chains, to world space;
//   4. frustum culling, level of detail, capsule instances and indirect draw arguments; a near
//      character of a kind with a skinned mesh is listed for its kind's mesh draw instead;
//   5. the effector-error statistics, reduced per subgroup (no barrier: on lavapipe a barrier
//      turns every invocation into a coroutine with its own stack, which cost more than the
//      rest of the pass), one partial per subgroup, summed by the host in a fixed order.
#extension GL_GOOGLE_include_directive : require
#extension GL_KHR_shader_subgroup_arithmetic : require
#extension GL_KHR_shader_subgroup_basic : require
#extension GL_KHR_shader_subgroup_ballot : require
#define CROWD_NEED_CROWD
#define CROWD_WRITE_DRAW_ARGS
#include "include/crowd_bindings.glsl"
#include "include/ik.glsl"
#include "include/motion.glsl"

layout(local_size_x = CROWD_POSE_GROUP_SIZE) in;

// What the crowd's kinds use, fixed when the pipeline is created (engine/crowd_renderer.cpp): a
// path no character takes is compiled out. On lavapipe every invocation pays for the whole
// shader's size, taken or not (measured: 10,000 humanoids 17.3 ms with every path, about 15 ms
// without the FABRIK, drop, rotation and mesh paths they never take).
layout(constant_id = CROWD_SPEC_FABRIK) const bool kAnyFabrik = true;
layout(constant_id = CROWD_SPEC_DROP) const bool kAnyDrop = true;
layout(constant_id = CROWD_SPEC_ROTATIONS) const bool kAnyRotations = true;
layout(constant_id = CROWD_SPEC_MESHES) const bool kAnyMesh = true;

// The pose is built in the world-joint buffer itself (character frame first, world last), not in
// private arrays: llvmpipe turns a dynamically indexed private array into a chain of selects over
// every element, which made a 64-joint pose array cost more than the whole rest of the pass.
// While posing, w holds flags: bit 0 the chain solve placed the joint, bit 1 it set its rotation.
const uint kPlaced = 1u;
const uint kTurned = 2u;

vec3 rotate_y(vec3 v, float c, float s) { return vec3(c * v.x + s * v.z, v.y, -s * v.x + c * v.z); }

bool sphere_visible(vec3 center, float radius) {
  for (int i = 0; i < 6; ++i)
    if (dot(frame.frustum[i].xyz, center) + frame.frustum[i].w < -radius) return false;
  return true;
}

// Joint spheres a shade darker than the bones they join, so joints read without striping a limb.
vec3 joint_shade(vec3 color) { return color * 0.82; }

Surface source_surface(uint mirrored) {
  SurfaceGpu g = motion.source[mirrored];
  Surface s;
  s.kind = uint(g.origin.w);
  s.origin = g.origin.xyz;
  s.center = g.center.xyz;
  s.radius = g.center.w;
  s.u = g.u_axis.xyz;
  s.v = g.v_axis.xyz;
  return s;
}

Surface target_surface(DriveGpu drive) {
  Surface s;
  s.kind = uint(drive.target.origin.w);
  s.origin = drive.target.origin.xyz;
  s.center = drive.target.center.xyz;
  s.radius = drive.target.center.w;
  s.u = drive.target.u_axis.xyz;
  s.v = drive.target.v_axis.xyz;
  return s;
}

JointLimitGpu joint_limit(uint joint) {
  SkeletonJoint j = skeleton[joint];
  JointLimitGpu limit;
  limit.kind = j.limit_kind;
  limit.axis = j.limit_axis;
  limit.min_angle = j.limit_min;
  limit.max_angle = j.limit_max;
  return limit;
}

// Below the largest float: a value at or past it is infinite, or became so on the way.
const float kFiniteBound = 3.0e38;

void pose_character(uint c, uint partial) {
  bool in_crowd = c < frame.counts.x;
  // `crowd bench` times the passes by stopping after one (FrameUniforms::counts.z, CROWD_STAGE_*).
  uint stage_limit = frame.counts.z;
  vec4 my_stats = vec4(0.0);
  vec4 my_counts = vec4(0.0);
  // A joint, target or error that is not finite: counted, and the run that sees one fails naming
  // the character. abs(NaN) < x is false, so one comparison catches NaN and infinity alike.
  bool broken = false;

  // Set by the posing phase, read by the capsule phase (after the subgroup's counters).
  CharacterGpu character;
  KindGpu kind;
  uint first = 0u, joint_count = 0u, base = 0u, bones = 0u;
  bool visible = false, coarse = false, distant = false, skinned = false, rotations = false;
  float cy = 1.0, sy = 0.0;  // cos and sin of the character's heading
  Vec4Array joint_rotations = Vec4Array(frame.addresses.joint_rotations);
  CharacterArray character_array = CharacterArray(frame.addresses.characters);
  FloatArray bone_scales = FloatArray(frame.addresses.bone_scales);
  Vec4Array joints_world = Vec4Array(frame.addresses.joints_world);
  CapsuleArray capsule_array = CapsuleArray(frame.addresses.capsules);

  if (in_crowd) {
    DriveArray drive_array = DriveArray(frame.addresses.drives);
    DriveResultArray drive_results = DriveResultArray(frame.addresses.drive_results);

    character = character_array.characters[c];
    kind = kinds[character.kind];
    cy = cos(character.yaw);
    sy = sin(character.yaw);
    first = kind.joints.x;
    joint_count = kind.joints.y;

    // 1. Rest pose (character frame), identity rotations.
    base = character.first_joint;
    rotations = kAnyRotations && (kind.flags & CROWD_KIND_TRACKS_ROTATIONS) != 0u;  // see KindGpu: some joint hangs off a chain joint
    for (uint j = 0u; j < joint_count; ++j) {
      SkeletonJoint joint = skeleton[first + j];
      vec3 offset = joint.rest_offset * bone_scales.values[base + j];
      vec3 p = joint.parent < 0 ? offset : joints_world.values[base + uint(joint.parent)].xyz + offset;
      joints_world.values[base + j] = vec4(p, 0.0);
      if (rotations) joint_rotations.values[base + j] = kQuatIdentity;
    }

    // 2. The driven chains. They share the character's point of the curve (the mirror chain
    // takes it mirrored).
    bool driven = kind.joints.z > 0u && frame.counts.y != 0u && stage_limit != CROWD_STAGE_REST_POSE;
    float curve_time = frame.time.x * character.speed + character.phase;
    vec3 curve_point = driven ? sample_curve(curve_time) : vec3(0.0);
    for (uint d = 0u; d < kind.joints.z && driven; ++d) {
      KindDriveGpu kind_drive = kind.drives[d];
      uint chain_first = kind_drive.chain_first;
      chain_bones = kind_drive.chain_bones;
      uint solver = kind_drive.solver;
      uint mirrored = kind_drive.mirrored;
      DriveGpu drive = drive_array.drives[character.first_drive + d];

      chain_has_limits = false;
      for (uint i = 0u; i <= chain_bones; ++i) {
        uint j = chain_joints[chain_first + i];
        chain_p[i] = joints_world.values[base + j].xyz;
        if (i == chain_bones) break;
        uint next = chain_joints[chain_first + i + 1u];
        SkeletonJoint child = skeleton[first + next];
        chain_length[i] = length(child.rest_offset * bone_scales.values[base + next]);
        chain_rest[i] = safe_normalize(child.rest_offset, vec3(0.0, 1.0, 0.0));
        chain_limit[i] = joint_limit(first + j);
        chain_has_limits = chain_has_limits || chain_limit[i].kind != CROWD_LIMIT_NONE;
      }

      Mapping mapping;
      mapping.source = source_surface(mirrored);
      mapping.source_grid = kind_drive.source_grid;
      mapping.cells = uvec2(kind_drive.grid_columns, kind_drive.grid_rows);
      mapping.target = target_surface(drive);
      mapping.target_grid = drive.target_grid;
      mapping.height_scale = drive.height_scale;
      mapping.mirrored = mirrored != 0u;
      uint mapping_case;
      vec3 local_target = map_curve_point(mapping, curve_point, mapping_case);
      bool clamped = false, dropped = false;
      if (kAnyDrop && kind_drive.reach_mode == CROWD_REACH_DROP)
        local_target = drop_unreachable(mapping, drive.reach, drive.reach_axis.xyz, curve_time, local_target, dropped, clamped);
      else
        clamped = clamp_to_reach(local_target, drive.reach, drive.reach_axis.xyz);
      vec3 target = drive.chain_root + local_target;

      IkResultGpu ik;
      ik.status = 0u;
      ik.error = 0.0;
      ik.iterations = 0u;
      if (stage_limit != CROWD_STAGE_MAPPING)
        ik = !kAnyFabrik || solver == CROWD_SOLVER_TWO_BONE ? solve_two_bone(target, kind_drive.pole.xyz)
                                         : solve_fabrik(target, motion.ik.x, uint(motion.ik.y));
      if (rotations) chain_rotations();
      for (uint i = 0u; i <= chain_bones; ++i) {
        uint j = chain_joints[chain_first + i];
        if (rotations) joint_rotations.values[base + j] = chain_global[i];
        uint flags = kTurned | (i == 0u ? 0u : kPlaced);
        vec4 current = joints_world.values[base + j];
        joints_world.values[base + j] = vec4(i == 0u ? current.xyz : chain_p[i], float(uint(current.w) | flags));
      }

      DriveResultGpu result;
      result.target_world = character.position + rotate_y(target, cy, sy);
      result.error = ik.error;
      result.clamped = clamped ? 1u : 0u;
      result.status = ik.status;
      result.iterations = ik.iterations;
      result.flags = mapping_case | (dropped ? CROWD_DRIVE_DROPPED : 0u);
      drive_results.results[character.first_drive + d] = result;
      broken = broken || !(abs(ik.error) < kFiniteBound) || !all(lessThan(abs(result.target_world), vec3(kFiniteBound)));
      my_stats += vec4(ik.error, 0.0, clamped ? 1.0 : 0.0, 1.0);
      my_stats.y = max(my_stats.y, ik.error);
      my_counts += vec4(dropped ? 1.0 : 0.0, ik.error > motion.ik.x ? 1.0 : 0.0, 0.0, 0.0);
    }

    if (stage_limit != CROWD_STAGE_FULL) in_crowd = false;  // timing a partial frame: nothing is drawn
  }
  if (in_crowd) {
    // 3. Forward kinematics around the solved chains (only where a joint hangs off a chain
    // joint: elsewhere the rest pass already placed every joint the chains did not), then to
    // world space.
    for (uint j = 0u; j < joint_count && rotations; ++j) {
      SkeletonJoint joint = skeleton[first + j];
      if (joint.parent < 0) continue;
      uint p = base + uint(joint.parent);
      vec4 current = joints_world.values[base + j];
      uint flags = uint(current.w);
      vec4 parent_rotation = joint_rotations.values[p];
      if ((flags & kPlaced) == 0u)
        joints_world.values[base + j] = vec4(
            joints_world.values[p].xyz + quat_rotate(parent_rotation, joint.rest_offset * bone_scales.values[base + j]),
            current.w);
      if ((flags & kTurned) == 0u) joint_rotations.values[base + j] = parent_rotation;
    }
    for (uint j = 0u; j < joint_count; ++j) {
      vec3 world = character.position + rotate_y(joints_world.values[base + j].xyz, cy, sy);
      joints_world.values[base + j] = vec4(world, 1.0);
      broken = broken || !all(lessThan(abs(world), vec3(kFiniteBound)));
    }

    // 4. Culling, level of detail, capsules.
    vec3 center = character.position + rotate_y(character.bounds_center, cy, sy);
    float radius = character.bounds_radius;
    visible = sphere_visible(center, radius);
    float distance = max(length(center - frame.camera_position.xyz), 1e-3);
    float pixels = radius / distance * frame.camera_position.w;
    distant = visible && pixels < frame.lod.y;
    coarse = visible && !distant && pixels < frame.lod.x;
    skinned = kAnyMesh && visible && !distant && !coarse && kind.mesh != 0u && pixels >= frame.lod.z;
    bones = !visible ? 0u : distant ? 1u : coarse ? kind.joints.w : skinned ? 0u : joint_count - 1u;
  }

  // The subgroup reserves its capsules with one atomic instead of one per character: on
  // lavapipe every atomic on the shared counters is a serialised, cache-bouncing operation.
  uint offset_in_subgroup = subgroupExclusiveAdd(bones);
  uint subgroup_bones = subgroupAdd(bones);
  uint visible_count = subgroupAdd(visible ? 1u : 0u);
  uint coarse_count = subgroupAdd(coarse ? 1u : 0u);
  uint distant_count = subgroupAdd(distant ? 1u : 0u);
  uint skinned_count = subgroupAdd(skinned ? 1u : 0u);
  uint subgroup_first = 0u;
  if (subgroupElect() && subgroup_bones + skinned_count > 0u) {
    subgroup_first = atomicAdd(draw_args.capsule_count, subgroup_bones);
    atomicAdd(draw_args.skinned_characters, skinned_count);
    atomicAdd(draw_args.visible_characters, visible_count);
    atomicAdd(draw_args.coarse_characters, coarse_count);
    atomicAdd(draw_args.distant_characters, distant_count);
    atomicMax(draw_args.instance_count, (subgroup_first + subgroup_bones + frame.counts.w - 1u) / frame.counts.w);
  }
  subgroup_first = subgroupBroadcastFirst(subgroup_first);

  if (visible) {
    {
      uint first_capsule = subgroup_first + offset_in_subgroup;
      uint tint = packUnorm4x8(vec4(character.tint, 1.0));
      uint joint_tint = packUnorm4x8(vec4(joint_shade(character.tint), 1.0));
      uint written = 0u;
      if (distant) {
        // A few pixels tall: one upright capsule in the character's colour says "someone here".
        float s = bone_scales.values[base];
        CapsuleInstance body;
        body.radius = kind.silhouette.z * s;
        body.a = character.position + vec3(0.0, kind.silhouette.x * s + body.radius, 0.0);
        body.b = character.position + vec3(0.0, max(kind.silhouette.y * s - body.radius, kind.silhouette.x * s + body.radius), 0.0);
        body.color_rgba8 = tint;
        body.sphere_a = 0.0;
        body.sphere_b = 0.0;
        body.joint_color_rgba8 = tint;
        body.pad0 = 0u;
        capsule_array.capsules[first_capsule] = body;
      }
      for (uint j = 1u; j < joint_count && !distant && !skinned; ++j) {
        SkeletonJoint joint = skeleton[first + j];
        if (coarse && joint.lod_bone == 0u) continue;
        uint parent = uint(coarse ? joint.coarse_parent : joint.parent);
        float bone_scale = bone_scales.values[base + j];
        CapsuleInstance bone;
        bone.a = joints_world.values[base + parent].xyz;
        bone.b = joints_world.values[base + j].xyz;
        bone.radius = joint.radius * bone_scale;
        bone.color_rgba8 = joint.color_rgba8 != 0u ? joint.color_rgba8 : tint;
        bone.sphere_a = joint.draws_parent_sphere != 0u
                            ? skeleton[first + parent].sphere_radius * bone_scales.values[base + parent]
                            : 0.0;
        bone.sphere_b = joint.sphere_radius * bone_scale;
        bone.joint_color_rgba8 = joint.sphere_color_rgba8 != 0u ? joint.sphere_color_rgba8
                                 : joint.color_rgba8 != 0u     ? joint.color_rgba8
                                                               : joint_tint;
        bone.pad0 = 0u;
        capsule_array.capsules[first_capsule + written] = bone;
        ++written;
      }
    }
  }

  // A near skinned character joins its kind's mesh draw (and that draw's ground shadows). Few
  // characters are near, so one atomic each costs little.
  if (skinned) {
    MeshDrawArgsArray mesh_args = MeshDrawArgsArray(frame.addresses.mesh_draw_args);
    uint m = kind.mesh - 1u;
    uint slot = atomicAdd(mesh_args.draws[m].instance_count, 1u);
    atomicAdd(mesh_args.draws[m].shadow_instance_count, 1u);
    UintArray(frame.addresses.mesh_instances).values[mesh_args.draws[m].instance_base + slot] = c;
  }

  // 5. Statistics.
  vec4 sums = subgroupAdd(my_stats);
  float largest = subgroupMax(my_stats.y);
  vec4 counts = subgroupAdd(my_counts);
  float broken_count = subgroupAdd(broken ? 1.0 : 0.0);
  uint first_broken = subgroupMin(broken ? c : 0xffffffffu);
  if (subgroupElect()) {
    stats[partial].values = vec4(sums.x, largest, sums.z, sums.w);
    stats[partial].counts = vec4(counts.xy, broken_count, first_broken == 0xffffffffu ? -1.0 : float(first_broken));
  }
}

// Character blocks one after the other; a block's subgroups write the statistics partials they
// would write as work groups of their own, so the host's sum is the same in the same order.
void main() {
  for (uint k = 0u; k < CROWD_POSE_CHARACTERS_PER_INVOCATION; ++k) {
    uint block = gl_WorkGroupID.x * CROWD_POSE_CHARACTERS_PER_INVOCATION + k;
    pose_character(block * CROWD_POSE_GROUP_SIZE + gl_LocalInvocationID.x, block * gl_NumSubgroups + gl_SubgroupID);
  }
}
