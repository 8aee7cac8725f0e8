#version 460
// The naive reference renderer of `crowd bench --baselines`: each character one instance of a
// capsule mesh, each capsule a hexagonal prism of 12 triangles along its bone (36 vertices, no
// index reuse), transformed in the vertex shader. What the impostors and levels of detail are
// measured against.
#extension GL_GOOGLE_include_directive : require
#include "include/crowd_bindings.glsl"

layout(push_constant) uniform MeshBaselinePush { uvec4 counts; } push;  // x capsules per character

layout(location = 0) out vec3 out_normal;  // world
layout(location = 1) flat out uint out_color;

void main() {
  uint local = uint(gl_VertexIndex);
  uint capsule_index = uint(gl_InstanceIndex) * push.counts.x + local / 36u;
  uint corner = local % 36u;
  CapsuleInstance capsule = CapsuleArray(frame.addresses.capsules).capsules[capsule_index];
  // Side s of 6, triangle t of 2, vertex k of 3: (s, 0) (s+1, 0) (s+1, 1) and (s, 0) (s+1, 1) (s, 1).
  uint side = corner / 6u, k = corner % 6u;
  const uint around[6] = uint[6](0u, 1u, 1u, 0u, 1u, 0u);
  const uint along[6] = uint[6](0u, 0u, 1u, 0u, 1u, 1u);
  float angle = float(side + around[k]) * (3.14159265 / 3.0);
  vec3 axis = capsule.b - capsule.a;
  vec3 w = normalize(axis + vec3(0.0, 1e-6, 0.0));
  vec3 u = normalize(cross(w, abs(w.y) < 0.9 ? vec3(0.0, 1.0, 0.0) : vec3(1.0, 0.0, 0.0)));
  vec3 v = cross(w, u);
  vec3 normal = cos(angle) * u + sin(angle) * v;
  vec3 position = (along[k] == 0u ? capsule.a : capsule.b) + capsule.radius * normal;
  out_normal = normal;
  out_color = capsule.color_rgba8;
  gl_Position = frame.view_projection * vec4(position, 1.0);
}
