// GLSL twin of retarget/ik/direction_math.h: unit directions and the rotations between them.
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

// atan for |x| <= 1 ... any x, to about one float ulp (Cephes' atanf: two range reductions and
// a degree-9 odd polynomial). The driver's atan may be much coarser (llvmpipe lowers it to a
// short polynomial), and the CPU reference uses libm's: IK against joint limits amplifies the
// difference, so the GPU crowd computes its own.
float precise_atan(float x) {
  float sign_x = x < 0.0 ? -1.0 : 1.0;
  x = abs(x);
  float base = 0.0;
  if (x > 2.414213562373095) {
    base = 1.5707963267948966;
    x = -1.0 / x;
  } else if (x > 0.4142135623730950) {
    base = 0.7853981633974483;
    x = (x - 1.0) / (x + 1.0);
  }
  float z = x * x;
  float y = base + ((((8.05374449538e-2 * z - 1.38776856032e-1) * z + 1.99777106478e-1) * z - 3.33329491539e-1) * z * x + x);
  return sign_x * y;
}

// atan2 that is 0 at the origin (GLSL leaves atan(0, 0) undefined; C's atan2 gives 0).
float atan2_safe(float y, float x) {
  if (x == 0.0) return y == 0.0 ? 0.0 : (y > 0.0 ? 1.5707963267948966 : -1.5707963267948966);
  float a = precise_atan(y / x);
  if (x > 0.0) return a;
  return y >= 0.0 ? a + 3.141592653589793 : a - 3.141592653589793;
}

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
