// Export meshes: a glTF character's own, or boxes around the bones. The boxes are the simplest
// closed shape that shows each bone's length, direction and twist (a capsule's roundness would
// hide the twist) in 24 vertices and 12 triangles a bone.
#include "assets/gltf_export_mesh.h"

#include <glm/geometric.hpp>

#include "assets/kind_assets.h"
#include "retarget/ik/direction_math.h"

namespace crowd::assets {
namespace {

// An oriented box: `center` and three orthogonal half-extent vectors, right-handed
// (cross(e0, e1) along e2), each face with its own normal, all vertices bound to `joint`.
void add_box(ExportMesh& mesh, glm::vec3 center, const std::array<glm::vec3, 3>& e, int joint) {
  for (int axis = 0; axis < 3; ++axis) {
    for (const float side : {1.0f, -1.0f}) {
      const glm::vec3 normal_extent = e[static_cast<std::size_t>(axis)] * side;
      // cross(a, b) points along the face's outward normal, so the corners below run
      // counter-clockwise seen from outside.
      glm::vec3 a = e[static_cast<std::size_t>((axis + 1) % 3)], b = e[static_cast<std::size_t>((axis + 2) % 3)];
      if (side < 0.0f) std::swap(a, b);
      const auto first = static_cast<std::uint32_t>(mesh.positions.size());
      const glm::vec3 face = center + normal_extent;
      for (const glm::vec3 corner : {face - a - b, face + a - b, face + a + b, face - a + b}) {
        mesh.positions.push_back(corner);
        mesh.normals.push_back(glm::normalize(normal_extent));
        mesh.joints.push_back({static_cast<std::uint16_t>(joint), 0, 0, 0});
        mesh.weights.emplace_back(1.0f, 0.0f, 0.0f, 0.0f);
      }
      mesh.indices.insert(mesh.indices.end(), {first, first + 1, first + 2, first, first + 2, first + 3});
    }
  }
}

ExportMesh bone_boxes(const retarget::Skeleton& skeleton) {
  const std::vector<glm::vec3> rest = skeleton.rest_positions();
  ExportMesh mesh;
  for (std::size_t k = 1; k < skeleton.joints.size(); ++k) {
    const int parent = skeleton.joints[k].parent;
    const glm::vec3 from = rest[static_cast<std::size_t>(parent)];
    const glm::vec3 bone = rest[k] - from;
    const float length = glm::length(bone);
    if (!(length > retarget::kMinDirectionLength)) continue;
    const glm::vec3 along = bone / length;
    const glm::vec3 across = retarget::any_perpendicular(along);
    const float radius = skeleton.joints[k].radius;
    add_box(mesh, from + bone * 0.5f, {bone * 0.5f, across * radius, glm::cross(along, across) * radius}, parent);
  }
  if (mesh.positions.empty()) {
    const float r = skeleton.joints.front().radius;
    add_box(mesh, rest.front(), {glm::vec3(r, 0.0f, 0.0f), glm::vec3(0.0f, r, 0.0f), glm::vec3(0.0f, 0.0f, r)}, 0);
  }
  return mesh;
}

ExportMesh character_mesh(const GltfCharacter& character) {
  ExportMesh mesh;
  for (const SkinnedVertex& v : character.vertices) {
    mesh.positions.push_back(v.position);
    mesh.normals.push_back(v.normal);
    mesh.uvs.push_back(v.uv);
    mesh.colors.push_back(v.color);
    mesh.joints.push_back({v.joints[0], v.joints[1], v.joints[2], v.joints[3]});
    mesh.weights.push_back(v.weights);
  }
  mesh.indices = character.indices;
  return mesh;
}

}  // namespace

ExportMesh kind_export_mesh(const retarget::KindSpec& kind) {
  if (const auto* gltf = dynamic_cast<const GltfKindAsset*>(kind.asset.get())) return character_mesh(gltf->character);
  return bone_boxes(kind.skeleton);
}

std::vector<int> skin_scale_joints(const retarget::Skeleton& skeleton) {
  const std::size_t n = skeleton.joints.size();
  std::vector<int> scale_joints(n, -1);
  // Parents precede children, so the first child met is the one with the lowest index.
  for (std::size_t j = n; j-- > 1;) scale_joints[static_cast<std::size_t>(skeleton.joints[j].parent)] = static_cast<int>(j);
  for (std::size_t j = 0; j < n; ++j)
    if (scale_joints[j] < 0) scale_joints[j] = static_cast<int>(j);
  return scale_joints;
}

}  // namespace crowd::assets
