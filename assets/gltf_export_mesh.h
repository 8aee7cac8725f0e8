// The mesh a kind's characters wear in an exported glTF (assets/animation_export.h's crowd_glb):
// vertex arrays in the kind's rest pose at scale 1 (character frame, m), each vertex bound to
// skeleton joints by index. Separate from the file's assembly so that the choice of mesh stays
// in one place.
#pragma once
#include <array>
#include <cstdint>
#include <vector>

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include "retarget/scene/scene.h"

namespace crowd::assets {

struct ExportMesh {
  std::vector<glm::vec3> positions;
  std::vector<glm::vec3> normals;                     // unit
  std::vector<glm::vec2> uvs;                         // empty: none
  std::vector<glm::vec4> colors;                      // linear RGBA; empty: none
  std::vector<std::array<std::uint16_t, 4>> joints;   // skeleton joint indices
  std::vector<glm::vec4> weights;                     // sum 1
  std::vector<std::uint32_t> indices;                 // triangles, counter-clockwise from outside
};

// A kind whose skeleton came from a glTF character (its asset a GltfKindAsset): that character's
// mesh. Any other kind: per bone of non-zero length a box from its parent joint to its far joint,
// as wide as twice the bone's radius, every vertex bound to the parent joint alone (the joint
// whose rotation turns the bone; the boxes of a joint with several children therefore scale
// with its first child's bone, exactly right only where the children's bone scales agree, as in
// every builtin skeleton); a skeleton without such a bone gets a cube of the root's radius about
// the root.
ExportMesh kind_export_mesh(const retarget::KindSpec& kind);

// Per joint, the joint whose bone scale the skin bound to it takes (s_j in animation_export.h):
// its first child (lowest index; the bone leaving it, so a forearm's box grows with the forearm),
// a leaf itself. The GPU's skinned meshes take the same (engine/skinned_meshes.cpp).
std::vector<int> skin_scale_joints(const retarget::Skeleton& skeleton);

}  // namespace crowd::assets
