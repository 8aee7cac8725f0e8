#version 460
// Overlay lines (the stored curve, mapped curves, target surface grids): world-space vertices
// pulled by device address, two per line segment.
#extension GL_GOOGLE_include_directive : require
#include "include/crowd_bindings.glsl"

layout(buffer_reference, std430, buffer_reference_align = 16) readonly buffer LineArray { LineVertex vertices[]; };
layout(push_constant) uniform Push { uvec2 address; } push;

layout(location = 0) flat out vec3 out_color;

void main() {
  LineVertex v = LineArray(push.address).vertices[gl_VertexIndex];
  out_color = v.color.rgb;
  gl_Position = frame.view_projection * vec4(v.position.xyz, 1.0);
}
