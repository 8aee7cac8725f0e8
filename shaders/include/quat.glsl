// Quaternions as vec4 (xyz vector part, w scalar part), with the same formulas as GLM, so that
// the GPU crowd reproduces the CPU reference (retarget/) to float rounding.
#ifndef CROWD_QUAT_GLSL
#define CROWD_QUAT_GLSL

const vec4 kQuatIdentity = vec4(0.0, 0.0, 0.0, 1.0);

vec4 quat_mul(vec4 p, vec4 q) {
  return vec4(p.w * q.x + p.x * q.w + p.y * q.z - p.z * q.y,
              p.w * q.y + p.y * q.w + p.z * q.x - p.x * q.z,
              p.w * q.z + p.z * q.w + p.x * q.y - p.y * q.x,
              p.w * q.w - p.x * q.x - p.y * q.y - p.z * q.z);
}

vec3 quat_rotate(vec4 q, vec3 v) {
  vec3 uv = cross(q.xyz, v);
  vec3 uuv = cross(q.xyz, uv);
  return v + ((uv * q.w) + uuv) * 2.0;
}

vec4 quat_conjugate(vec4 q) { return vec4(-q.xyz, q.w); }

vec4 quat_normalize(vec4 q) {
  float len = sqrt(dot(q, q));
  if (len <= 0.0) return kQuatIdentity;
  return q * (1.0 / len);
}

#endif
