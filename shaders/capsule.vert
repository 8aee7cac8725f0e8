#version 460
// A camera-facing quad that is guaranteed to cover a bone's silhouette under perspective (its
// capsule and the joint spheres at its ends); capsule.frag ray-casts them inside it. 4 vertices
// per bone (indexed), because lavapipe's vertex stage is single-threaded (LAVAPIPE.md).
//
// Geometry (view space, eye at the origin): the quad lies in the plane through the capsule's
// midpoint m, perpendicular to n = m/|m|. Each end of the segment is projected onto that plane
// from the eye. A sphere of radius r at distance L seen at angle θ from n has a tangent cone of
// half-angle α = asin(r/L); its section by the plane lies within dm·(tan(θ+α) − tan θ) of the
// projected centre (dm = |m|). Taking the largest α on the segment (nearest point) and the
// largest θ (an end) bounds every sphere of the capsule, so the quad is conservative. r is the
// largest of the capsule and joint-sphere radii.
#extension GL_GOOGLE_include_directive : require
#define CROWD_READ_DRAW_ARGS
#include "include/crowd_bindings.glsl"

layout(location = 0) flat out vec3 out_a;      // view space
layout(location = 1) flat out vec3 out_b;
layout(location = 2) flat out vec3 out_radii;  // capsule, sphere at a, sphere at b
layout(location = 3) flat out uvec2 out_colors; // bone, joints
layout(location = 4) out vec3 out_view_position; // this corner on the quad (view space)

void main() {
  uint capsule_index = gl_InstanceIndex * frame.counts.w + (uint(gl_VertexIndex) >> 2);
  if (capsule_index >= draw_args.capsule_count) {
    gl_Position = vec4(0.0, 0.0, 2.0, 1.0);  // past the far plane: the whole chunk tail is clipped
    return;
  }
  CapsuleInstance capsule = CapsuleArray(frame.addresses.capsules).capsules[capsule_index];
  vec3 a = (frame.view * vec4(capsule.a, 1.0)).xyz;
  vec3 b = (frame.view * vec4(capsule.b, 1.0)).xyz;
  float r = max(capsule.radius, max(capsule.sphere_a, capsule.sphere_b));

  vec3 m = 0.5 * (a + b);
  float dm = max(length(m), 1e-4);
  vec3 n = m / dm;
  float da = max(dot(a, n), 1e-3);
  float db = max(dot(b, n), 1e-3);
  vec3 a_plane = a * (dm / da);
  vec3 b_plane = b * (dm / db);

  // Nearest point of the segment to the eye gives the widest cone.
  vec3 ab = b - a;
  float t = clamp(-dot(a, ab) / max(dot(ab, ab), 1e-12), 0.0, 1.0);
  float nearest = max(length(a + ab * t), r * 1.0001);
  float alpha = asin(min(r / nearest, 0.999));
  float theta = acos(clamp(min(da / max(length(a), 1e-6), db / max(length(b), 1e-6)), -1.0, 1.0));
  // θ + α near 90° happens only for a bone right at the eye (an end nearly beside the camera):
  // the bound blows up there, so use a quad as wide as the bone instead (may clip such close-ups).
  float w = theta + alpha < 1.5 ? dm * (tan(theta + alpha) - tan(theta)) : length(b - a) + 2.0 * r;

  vec3 axis = b_plane - a_plane;
  float axis_length = length(axis);
  vec3 u = axis_length > 1e-6 ? axis / axis_length : normalize(cross(n, abs(n.y) < 0.9 ? vec3(0, 1, 0) : vec3(1, 0, 0)));
  vec3 v = normalize(cross(n, u));

  uint corner = uint(gl_VertexIndex) & 3u;
  float along = (corner & 1u) != 0u ? 1.0 : -1.0;
  float side = (corner & 2u) != 0u ? 1.0 : -1.0;
  vec3 position = (along < 0.0 ? a_plane - u * w : b_plane + u * w) + v * (side * w);

  out_a = a;
  out_b = b;
  out_radii = vec3(capsule.radius, capsule.sphere_a, capsule.sphere_b);
  out_colors = uvec2(capsule.color_rgba8, capsule.joint_color_rgba8);
  out_view_position = position;
  gl_Position = frame.projection * vec4(position, 1.0);
}
