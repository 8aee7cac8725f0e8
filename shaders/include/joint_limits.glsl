// GLSL twin of retarget/ik/joint_limits.h: hinge and cone limits, nearest allowed direction.
#ifndef CROWD_JOINT_LIMITS_GLSL
#define CROWD_JOINT_LIMITS_GLSL
#include "direction_math.glsl"
#include "shared/gpu_types.h"  // the CROWD_* codes

const float kLimitSlack = 1e-5;
const float kPi = 3.14159265358979;

struct JointLimitGpu {
  uint kind;
  vec3 axis;
  float min_angle;
  float max_angle;
};

float circular_distance(float a, float b) {
  float d = mod(abs(a - b), 2.0 * kPi);
  return d > kPi ? 2.0 * kPi - d : d;
}

// Returns the limited direction; `moved` says whether the limit moved it.
vec3 apply_joint_limit(JointLimitGpu limit, vec3 rest_direction, vec3 direction, out bool moved) {
  moved = false;
  if (limit.kind == CROWD_LIMIT_HINGE) {
    vec3 axis = safe_normalize(limit.axis, vec3(0.0, 1.0, 0.0));
    vec3 reference = safe_normalize(rest_direction - axis * dot(axis, rest_direction), any_perpendicular(axis));
    vec3 side = cross(axis, reference);
    vec3 in_plane = direction - axis * dot(axis, direction);
    float angle;
    if (length(in_plane) <= kMinDirectionLength) {
      angle = min(max(0.0, limit.min_angle), limit.max_angle);
    } else {
      angle = atan2_safe(dot(in_plane, side), dot(in_plane, reference));
      if (angle < limit.min_angle || angle > limit.max_angle)
        angle = circular_distance(angle, limit.min_angle) <= circular_distance(angle, limit.max_angle)
                    ? limit.min_angle
                    : limit.max_angle;
    }
    vec3 result = reference * cos(angle) + side * sin(angle);
    moved = angle_between(direction, result) > kLimitSlack;
    return result;
  }
  if (limit.kind == CROWD_LIMIT_CONE) {
    vec3 axis = safe_normalize(limit.axis, vec3(0.0, 1.0, 0.0));
    float angle = angle_between(direction, axis);
    if (angle <= limit.max_angle) return direction;
    vec3 rest_side = safe_normalize(rest_direction - axis * dot(axis, rest_direction), any_perpendicular(axis));
    vec3 side = safe_normalize(direction - axis * dot(axis, direction), rest_side);
    moved = angle - limit.max_angle > kLimitSlack;
    return axis * cos(limit.max_angle) + side * sin(limit.max_angle);
  }
  return direction;
}

#endif
