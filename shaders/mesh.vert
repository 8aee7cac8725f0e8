#version 460
// A skinned character mesh (linear blend skinning) posed by the compute pass: each vertex follows
// up to four joints as p_j + yaw · R_j · (s_j · (v − rest_j)), with p_j the joint's world
// position, R_j its rotation from rest in the character frame (both from crowd_pose.comp), s_j its
// bone scale and rest_j where it stands in the kind's rest pose. One instance per near character
// of the kind (the compute pass lists them); the mesh is the kind's, shared.
#extension GL_GOOGLE_include_directive : require
#include "include/crowd_bindings.glsl"
#include "include/mesh_push.glsl"
#include "include/quat.glsl"

layout(location = 0) out vec3 out_normal;  // world
layout(location = 1) out vec2 out_uv;
layout(location = 2) out vec4 out_color;   // the material's colour, tinted a little by the character's
layout(location = 3) out vec3 out_world;

vec3 rotate_y(vec3 v, float c, float s) { return vec3(c * v.x + s * v.z, v.y, -s * v.x + c * v.z); }

void main() {
  uint c = UintArray(frame.addresses.mesh_instances).values[mesh_push.instance_base + gl_InstanceIndex];
  CharacterGpu character = CharacterArray(frame.addresses.characters).characters[c];
  MeshVertex vertex = MeshVertexArray(frame.addresses.mesh_vertices).vertices[gl_VertexIndex];
  MeshJointArray mesh_joints = MeshJointArray(frame.addresses.mesh_joints);
  FloatArray bone_scales = FloatArray(frame.addresses.bone_scales);
  Vec4Array joints_world = Vec4Array(frame.addresses.joints_world);
  Vec4Array joint_rotations = Vec4Array(frame.addresses.joint_rotations);
  float cy = cos(character.yaw), sy = sin(character.yaw);

  vec3 position = vec3(0.0), normal = vec3(0.0);
  for (uint k = 0u; k < 4u; ++k) {
    float w = vertex.weights[k];
    if (w <= 0.0) continue;
    uint j = (vertex.joints >> (8u * k)) & 255u;
    MeshJoint joint = mesh_joints.joints[mesh_push.joint_base + j];
    uint at = character.first_joint + j;
    float s = bone_scales.values[character.first_joint + joint.scale_joint];
    vec4 q = joint_rotations.values[at];
    position += w * (joints_world.values[at].xyz + rotate_y(quat_rotate(q, s * (vertex.position - joint.rest_position)), cy, sy));
    normal += w * rotate_y(quat_rotate(q, vertex.normal), cy, sy);
  }
  out_normal = normal;
  out_uv = vec2(vertex.u, vertex.v);
  // The tint varies a crowd without hiding the character's own colours.
  out_color = vec4(vertex.color.rgb * mix(vec3(1.0), character.tint, 0.4), vertex.color.a);
  out_world = position;
  gl_Position = frame.view_projection * vec4(position, 1.0);
}
