#version 460
// A soft round contact shadow on the ground under each near skinned character (one quad per
// instance, the same instances as its kind's mesh draw), so the characters stand on the ground.
#extension GL_GOOGLE_include_directive : require
#include "include/crowd_bindings.glsl"
#include "include/mesh_push.glsl"

layout(location = 0) out vec2 out_local;  // -1 … 1 across the quad

void main() {
  uint c = UintArray(frame.addresses.mesh_instances).values[mesh_push.instance_base + gl_InstanceIndex];
  CharacterGpu character = CharacterArray(frame.addresses.characters).characters[c];
  float scale = FloatArray(frame.addresses.bone_scales).values[character.first_joint];
  const vec2 corners[6] = vec2[](vec2(-1, -1), vec2(1, -1), vec2(-1, 1), vec2(-1, 1), vec2(1, -1), vec2(1, 1));
  vec2 corner = corners[gl_VertexIndex % 6];
  float r = mesh_push.shadow_radius * max(scale, 1e-3);
  // A millimetre above the ground: the depth test keeps it under the feet, never over them.
  vec3 world = vec3(character.position.x + corner.x * r, 0.001, character.position.z + corner.y * r);
  out_local = corner;
  gl_Position = frame.view_projection * vec4(world, 1.0);
}
