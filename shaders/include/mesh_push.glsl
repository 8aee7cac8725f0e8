// Push constants of the skinned-mesh and shadow draws (engine/skinned_meshes.cpp): one mesh kind
// per draw.
#ifndef CROWD_MESH_PUSH_GLSL
#define CROWD_MESH_PUSH_GLSL
layout(push_constant) uniform MeshPush {
  uint joint_base;      // the kind's first joint in the skeleton table (MeshJoint array)
  float shadow_radius;  // m at scale 1: the ground shadow's radius
  uint instance_base;   // the kind's first slot in the mesh-instance array
  uint pad1;
} mesh_push;
#endif
