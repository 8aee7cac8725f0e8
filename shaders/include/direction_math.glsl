// GLSL twin of retarget/direction_math.h: unit directions and the rotations between them.
#ifndef CROWD_DIRECTION_MATH_GLSL
#define CROWD_DIRECTION_MATH_GLSL
#include "quat.glsl"

const float kMinDirectionLength = 1e-12;

vec3 safe_normalize(vec3 v, vec3 fallback) {
  float len = length(v);
  return len > kMinDirectionLength ? v / len : fallback;
}

vec3 any_perpendicular(vec3 v) {
  vec3 m = abs(v);
  vec3 axis = vec3(1.0, 0.0, 0.0);
  if (m.y < m.x && m.y <= m.z)
    axis = vec3(0.0, 1.0, 0.0);
  else if (m.z < m.x && m.z < m.y)
    axis = vec3(0.0, 0.0, 1.0);
  return safe_normalize(cross(v, axis), vec3(1.0, 0.0, 0.0));
}

// atan2 that is 0 at the origin (GLSL leaves atan(0, 0) undefined; C's atan2 gives 0).
float atan2_safe(float y, float x) { return (x == 0.0 && y == 0.0) ? 0.0 : atan(y, x); }

float angle_between(vec3 a, vec3 b) { return atan2_safe(length(cross(a, b)), dot(a, b)); }

vec4 minimal_rotation(vec3 from, vec3 to) {
  vec3 c = cross(from, to);
  float sine = length(c);
  float cosine = dot(from, to);
  vec3 axis;
  if (sine > 1e-7) {
    axis = safe_normalize(c - from * dot(from, c), any_perpendicular(from));
  } else if (cosine > 0.0) {
    return kQuatIdentity;
  } else {
    axis = any_perpendicular(from);
  }
  float half_angle = 0.5 * atan2_safe(sine, cosine);
  return vec4(axis * sin(half_angle), cos(half_angle));
}

#endif
