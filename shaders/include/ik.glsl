// GLSL twin of the CPU reference IK (retarget/ik/ik_chain.h, ik_two_bone.h, ik_fabrik.h): the
// analytic two-bone solve and FABRIK with joint limits, operation for operation, so that the GPU
// crowd matches the CPU reference to float rounding. The chain being solved lives in private
// globals (one invocation solves one chain at a time); the chain root's parent frame is the
// character's (identity), as in retarget/method/character_retarget.h.
#ifndef CROWD_IK_GLSL
#define CROWD_IK_GLSL
#include "joint_limits.glsl"
#include "shared/gpu_types.h"  // the CROWD_* codes

// The longest driven chain of the crowd's kinds (≤ CROWD_MAX_CHAIN_BONES), set when the pipeline is
// created (CROWD_SPEC_CHAIN_BONES): the private arrays below are sized by it, and on lavapipe
// every invocation pays for their size whether it uses them or not (measured: sized for 16 bones,
// a 10,000-humanoid pass took 26 ms; for their 2 bones, 18 ms).
layout(constant_id = CROWD_SPEC_CHAIN_BONES) const uint kChainBones = CROWD_MAX_CHAIN_BONES;
vec3 chain_p[kChainBones + 1u];        // joints, root to effector (character frame)
float chain_length[kChainBones];
vec3 chain_rest[kChainBones];         // bone i's unit rest direction in G_{i-1}
JointLimitGpu chain_limit[kChainBones];
vec4 chain_global[kChainBones + 1u];   // G_i after chain_rotations()
uint chain_bones;
bool chain_has_limits;

struct IkResultGpu {
  uint status;
  float error;
  uint iterations;
};

float chain_max_reach() {
  float total = 0.0;
  for (uint i = 0u; i < chain_bones; ++i) total += chain_length[i];
  return total;
}

float chain_min_reach() {
  float total = 0.0, longest = 0.0;
  for (uint i = 0u; i < chain_bones; ++i) {
    total += chain_length[i];
    longest = max(longest, chain_length[i]);
  }
  return min(total, max(0.0, 2.0 * longest - total));
}

uint ik_classify(float error, float tolerance, float target_distance, bool limited) {
  if (error <= tolerance) return CROWD_IK_REACHED;
  if (target_distance > chain_max_reach() || target_distance < chain_min_reach()) return CROWD_IK_OUT_OF_REACH;
  return limited ? CROWD_IK_LIMITED : CROWD_IK_ITERATION_CAP;
}

// ---- Two-bone (retarget/ik/ik_two_bone.h), soften 0 -------------------------------------------

struct TwoBoneHinge {
  vec3 reference;  // f(0)
  vec3 side;       // f(π/2)
  float min_angle;
  float max_angle;
};

// The mid joint's hinge, or the virtual one that bends toward the pole.
TwoBoneHinge two_bone_hinge(vec3 pole) {
  vec3 r0 = chain_rest[0];
  TwoBoneHinge hinge;
  vec3 axis;
  if (chain_limit[1].kind == CROWD_LIMIT_HINGE) {
    axis = safe_normalize(chain_limit[1].axis, vec3(0.0, 1.0, 0.0));
    vec3 r1 = chain_rest[1];
    hinge.reference = safe_normalize(r1 - axis * dot(axis, r1), any_perpendicular(axis));
    hinge.min_angle = chain_limit[1].min_angle;
    hinge.max_angle = chain_limit[1].max_angle;
  } else {
    vec3 part = pole - r0 * dot(r0, pole);
    float len = length(part);
    vec3 toward_pole = len > 1e-6 * length(pole) && len > kMinDirectionLength ? part / len : any_perpendicular(r0);
    axis = normalize(cross(toward_pole, r0));
    hinge.reference = r0;
    hinge.min_angle = 0.0;
    hinge.max_angle = kPi;
  }
  hinge.side = cross(axis, hinge.reference);
  return hinge;
}

const float kRangeSlack = 1e-6;

bool into_hinge_range(TwoBoneHinge hinge, inout float angle) {
  for (int turn = 0; turn < 3; ++turn) {
    float candidate = turn == 0 ? angle : turn == 1 ? angle - 2.0 * kPi : angle + 2.0 * kPi;
    if (candidate >= hinge.min_angle - kRangeSlack && candidate <= hinge.max_angle + kRangeSlack) {
      angle = clamp(candidate, hinge.min_angle, hinge.max_angle);
      return true;
    }
  }
  return false;
}

// d(θ)² = base + k cos(θ − φ) (law: x base, y k, z φ; lengths: l1, l2, m = l2 ρ), evaluated as
// retarget/ik/ik_two_bone.cpp does, without the cancellation near a fold.
float law_distance(vec3 law, vec3 lengths, float angle) {
  float mc = lengths.z * cos(angle - law.z);
  return sqrt(max((lengths.x + mc) * (lengths.x + mc) + (lengths.y - mc) * (lengths.y + mc), 0.0));
}

IkResultGpu solve_two_bone(vec3 target, vec3 pole) {
  vec3 root = chain_p[0];
  vec3 r0 = chain_rest[0];
  float l1 = max(chain_length[0], 0.0);
  float l2 = max(chain_length[1], 0.0);
  TwoBoneHinge hinge = two_bone_hinge(pole);
  float a = dot(r0, hinge.reference);
  float b = dot(r0, hinge.side);
  vec3 lengths = vec3(l1, l2, l2 * sqrt(a * a + b * b));
  vec3 law = vec3(l1 * l1 + l2 * l2, 2.0 * l1 * lengths.z, atan2_safe(b, a));
  float straightest = law.z, foldest = law.z + kPi;
  bool has_straightest = into_hinge_range(hinge, straightest);
  bool has_foldest = into_hinge_range(hinge, foldest);
  float d_hi = has_straightest
                   ? law_distance(law, lengths, straightest)
                   : max(law_distance(law, lengths, hinge.min_angle), law_distance(law, lengths, hinge.max_angle));
  float d_lo = has_foldest
                   ? law_distance(law, lengths, foldest)
                   : min(law_distance(law, lengths, hinge.min_angle), law_distance(law, lengths, hinge.max_angle));
  d_hi = max(d_lo, d_hi);

  vec3 to_target = target - root;
  float distance = length(to_target);
  float solved = clamp(distance, d_lo, d_hi);

  float angle;
  if (!(law.y > 1e-30)) {
    angle = clamp(0.0, hinge.min_angle, hinge.max_angle);
  } else if (solved >= d_hi && has_straightest) {
    angle = straightest;
  } else if (solved <= d_lo && has_foldest) {
    angle = foldest;
  } else {
    float middle = 0.5 * (hinge.min_angle + hinge.max_angle);
    float phi = law.z;
    if (phi - middle > kPi) phi -= 2.0 * kPi;
    if (middle - phi > kPi) phi += 2.0 * kPi;
    bool plus_first = hinge.max_angle - phi >= phi - hinge.min_angle;
    float cosine = clamp((solved * solved - law.x) / law.y, -1.0, 1.0);
    float opening = atan2_safe(sqrt(max(1.0 - cosine * cosine, 0.0)), cosine);
    float first = plus_first ? law.z + opening : law.z - opening;
    float second = plus_first ? law.z - opening : law.z + opening;
    if (into_hinge_range(hinge, first)) {
      angle = first;
    } else if (into_hinge_range(hinge, second)) {
      angle = second;
    } else {
      float to_min = abs(law_distance(law, lengths, hinge.min_angle) - solved);
      float to_max = abs(law_distance(law, lengths, hinge.max_angle) - solved);
      angle = to_max < to_min || (to_max == to_min && plus_first) ? hinge.max_angle : hinge.min_angle;
    }
  }
  vec3 forearm = hinge.reference * cos(angle) + hinge.side * sin(angle);
  vec3 effector = r0 * l1 + forearm * l2;
  float reached = length(effector);

  vec3 direction = safe_normalize(to_target, safe_normalize(effector, r0));
  vec3 mirrored = effector - r0 * (2.0 * dot(r0, effector));
  vec3 gap = mirrored - direction * reached;
  vec3 normal = length(gap) > 1e-6 * max(reached, kMinDirectionLength)
                    ? normalize(gap)
                    : safe_normalize(r0 - direction * dot(r0, direction), any_perpendicular(direction));
  vec3 upper = -r0 + normal * (2.0 * dot(normal, r0));
  vec3 reflected = forearm - r0 * (2.0 * dot(r0, forearm));
  vec3 turned_forearm = reflected - normal * (2.0 * dot(normal, reflected));

  chain_p[1] = root + upper * l1;
  bool hinge_reachable = distance >= d_lo && distance <= d_hi;
  chain_p[2] = hinge_reachable && solved == distance ? target : chain_p[1] + turned_forearm * l2;
  IkResultGpu result;
  result.error = length(chain_p[2] - target);
  bool length_reachable = distance >= abs(l1 - l2) && distance <= l1 + l2;
  result.status = !length_reachable ? CROWD_IK_OUT_OF_REACH
                  : !hinge_reachable || solved < distance ? CROWD_IK_LIMITED
                                                          : CROWD_IK_REACHED;
  result.iterations = 0u;
  return result;
}

// ---- Shared by the iterative solvers (retarget/ik/ik_chain.cpp, ik_detail) ---------------------

vec3 bone_direction(uint i, vec3 fallback) { return safe_normalize(chain_p[i + 1u] - chain_p[i], fallback); }

vec4 next_frame(vec4 frame, vec3 rest_direction, vec3 world_direction) {
  vec3 local_direction = quat_rotate(quat_conjugate(frame), world_direction);
  return quat_normalize(quat_mul(frame, minimal_rotation(rest_direction, local_direction)));
}

vec4 frame_before(uint first) {
  vec4 frame = kQuatIdentity;
  for (uint i = 0u; i < first; ++i) {
    vec3 rest_world = quat_rotate(frame, chain_rest[i]);
    frame = next_frame(frame, chain_rest[i], bone_direction(i, rest_world));
  }
  return frame;
}

bool place_outward(uint first, vec4 frame) {
  bool limited = false;
  for (uint i = first; i < chain_bones; ++i) {
    vec3 rest = chain_rest[i];
    vec3 local_direction = quat_rotate(quat_conjugate(frame), bone_direction(i, quat_rotate(frame, rest)));
    if (chain_limit[i].kind != CROWD_LIMIT_NONE) {
      bool moved;
      local_direction = apply_joint_limit(chain_limit[i], rest, local_direction, moved);
      limited = limited || moved;
    }
    chain_p[i + 1u] = chain_p[i] + quat_rotate(frame, local_direction) * chain_length[i];
    frame = quat_normalize(quat_mul(frame, minimal_rotation(rest, local_direction)));
  }
  return limited;
}

void stretch_toward(vec3 target) {
  vec3 root = chain_p[0];
  vec3 fallback = safe_normalize(chain_p[chain_bones] - root, chain_rest[0]);
  vec3 direction = safe_normalize(target - root, fallback);
  for (uint i = 0u; i < chain_bones; ++i) chain_p[i + 1u] = chain_p[i] + direction * chain_length[i];
}

float off_line(vec3 p, vec3 root, vec3 line) {
  vec3 v = p - root;
  return length(v - line * dot(v, line));
}

void bend_if_straight(vec3 target) {
  const float kStraightFraction = 1e-4;
  const float kBendFraction = 0.1;
  uint n = chain_bones;
  float reach = chain_max_reach();
  vec3 root = chain_p[0];
  if (n < 2u || !(length(target - root) < reach * (1.0 - kStraightFraction))) return;
  vec3 farthest = root;
  for (uint i = 0u; i <= n; ++i)
    if (length(chain_p[i] - root) > length(farthest - root)) farthest = chain_p[i];
  vec3 line = safe_normalize(farthest - root, safe_normalize(target - root, vec3(0.0)));
  float slack = kStraightFraction * reach;
  if (off_line(target, root, line) > slack) return;
  for (uint i = 0u; i <= n; ++i)
    if (off_line(chain_p[i], root, line) > slack) return;
  vec3 axis_line = line == vec3(0.0) ? chain_rest[0] : line;
  vec3 side = any_perpendicular(axis_line);
  for (uint j = 1u; j < n; ++j) {
    if (chain_limit[j].kind != CROWD_LIMIT_HINGE) continue;
    vec3 turn = cross(quat_rotate(frame_before(j), chain_limit[j].axis), axis_line);
    if (!(length(turn) > kMinDirectionLength)) continue;
    side = normalize(turn) * (chain_limit[j].max_angle >= -chain_limit[j].min_angle ? -1.0 : 1.0);
    break;
  }
  for (uint i = 1u; i < n; ++i) {
    float arc = sin(3.14159265 * float(i) / float(n));
    chain_p[i] += side * (kBendFraction * reach * arc);
  }
}

// ---- FABRIK (retarget/ik/ik_fabrik.cpp) ---------------------------------------------------------

void fabrik_place_inward(vec3 target) {
  uint n = chain_bones;
  vec3 root = chain_p[0];
  chain_p[n] = target;
  for (uint k = n; k > 0u; --k) {
    uint i = k - 1u;
    vec3 fallback = safe_normalize(chain_p[i + 1u] - root, chain_rest[i]);
    vec3 direction = safe_normalize(chain_p[i + 1u] - chain_p[i], fallback);
    if (i > 0u && chain_limit[i].kind != CROWD_LIMIT_NONE) {
      vec3 candidate = chain_p[i + 1u] - direction * chain_length[i];
      vec4 grandparent = frame_before(i - 1u);
      vec3 parent_rest = chain_rest[i - 1u];
      vec3 parent_bone = safe_normalize(candidate - chain_p[i - 1u], quat_rotate(grandparent, parent_rest));
      vec4 parent = quat_normalize(quat_mul(
          grandparent, minimal_rotation(parent_rest, quat_rotate(quat_conjugate(grandparent), parent_bone))));
      bool moved;
      vec3 allowed = apply_joint_limit(chain_limit[i], chain_rest[i],
                                       quat_rotate(quat_conjugate(parent), direction), moved);
      if (moved) direction = quat_rotate(parent, allowed);
    }
    chain_p[i] = chain_p[i + 1u] - direction * chain_length[i];
  }
}

IkResultGpu solve_fabrik(vec3 target, float tolerance, uint max_iterations) {
  uint n = chain_bones;
  vec3 root = chain_p[0];
  float distance = length(target - root);
  tolerance = max(tolerance, 0.0);
  IkResultGpu result;
  result.iterations = 0u;
  if (!chain_has_limits && distance >= chain_max_reach()) {
    stretch_toward(target);
    result.error = length(chain_p[n] - target);
    result.status = ik_classify(result.error, tolerance, distance, false);
    return result;
  }
  bend_if_straight(target);
  bool limited = place_outward(0u, kQuatIdentity);
  result.error = length(chain_p[n] - target);
  uint stuck = 0u;
#define CROWD_STUCK_PASSES 1u  // retarget/ik/ik_chain.h kStuckPasses
  while (result.error > tolerance && result.iterations < max_iterations) {
    ++result.iterations;
    vec3 previous = chain_p[n];
    float previous_error = result.error;
    fabrik_place_inward(target);
    chain_p[0] = root;
    limited = place_outward(0u, kQuatIdentity);
    result.error = length(chain_p[n] - target);
    if (length(chain_p[n] - previous) < 1e-3 * tolerance) break;
    stuck = limited && result.error >= previous_error ? stuck + 1u : 0u;  // retarget/ik/ik_chain.h
    if (stuck >= CROWD_STUCK_PASSES) break;
  }
  result.status = ik_classify(result.error, tolerance, distance, limited);
  return result;
}

// G_i of the posed chain (retarget/ik/ik_chain.h, chain_rotations).
void chain_rotations() {
  vec4 frame = kQuatIdentity;
  for (uint i = 0u; i < chain_bones; ++i) {
    vec3 offset = chain_p[i + 1u] - chain_p[i];
    vec4 local_rotation = kQuatIdentity;
    if (length(offset) > kMinDirectionLength)
      local_rotation = minimal_rotation(chain_rest[i], quat_rotate(quat_conjugate(frame), normalize(offset)));
    frame = quat_normalize(quat_mul(frame, local_rotation));
    chain_global[i] = frame;
  }
  chain_global[chain_bones] = frame;
}

#endif
