// The skinned mesh of a glTF character (assets/gltf_character.h states the contract): every
// triangle primitive of the given mesh nodes merged into one vertex and index list, the bind
// pose skinned into the skin's rest pose.
#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include <tiny_gltf.h>

#include "assets/gltf_character.h"
#include "assets/gltf_skin.h"

namespace crowd::assets {

struct GltfMesh {
  std::vector<SkinnedVertex> vertices;  // m, character frame, rest pose
  std::vector<std::uint32_t> indices;   // triangles, into vertices
  int textured_material = -1;           // the first primitive's material with a base colour texture
};

// The meshes of nodes `mesh_nodes` (each with a mesh), bound to `skin`, scaled by `units`.
// Throws InputError (naming `source`, the mesh and the primitive) on a primitive that is not
// TRIANGLES, lacks POSITION, JOINTS_0 or WEIGHTS_0, has attributes of different counts or of an
// unexpected type, an index past its vertices, a joint index past the skin's joints, or a
// vertex whose weights do not sum to more than 0.
GltfMesh read_gltf_mesh(const tinygltf::Model& model, const std::vector<int>& mesh_nodes, const GltfSkin& skin, float units,
                        const std::string& source);

}  // namespace crowd::assets
