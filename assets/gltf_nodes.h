// A glTF 2.0 node hierarchy in its default transforms (the spec's §3.5, "Nodes and hierarchy"):
// what the scene looks like with no animation playing.
//
// A node's local transform is its `matrix` when it has one, else T · R · S from its
// `translation`, `rotation` (a unit quaternion x, y, z, w) and `scale` (each defaulting to the
// identity); its world transform is its parent's world transform times its local one, a root's
// (a node no other node lists as a child) its local one. Computed in double precision.
// Rejected (InputError "SOURCE: node N: ..."): a child index out of range, a node listed as the
// child of two nodes, a cycle, a matrix that is not 16 numbers, a translation, rotation or scale
// of the wrong length.
#pragma once
#include <string>
#include <vector>

#include <glm/mat4x4.hpp>
#include <tiny_gltf.h>

namespace crowd::assets {

struct NodePose {
  std::vector<int> parents;          // per node, its parent node, -1 for a root
  std::vector<glm::dmat4> world;     // per node, file units, the file's frame (+Y up)
};

NodePose default_node_pose(const tinygltf::Model& model, const std::string& source);

}  // namespace crowd::assets
