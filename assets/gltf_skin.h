// A glTF skin as a skeleton (assets/gltf_character.h states the contract): the order of its
// joints, their rest positions in the default node pose, and the matrices that carry bind-pose
// vertices into that rest pose.
#pragma once
#include <string>
#include <vector>

#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>
#include <tiny_gltf.h>

#include "assets/gltf_nodes.h"
#include "retarget/scene/skeleton.h"

namespace crowd::assets {

// The most joints a character may have (the GPU crowd's per-character joint budget).
inline constexpr std::size_t kMaxGltfJoints = 64;

struct GltfSkin {
  retarget::Skeleton skeleton;            // rest offsets and radii in metres, no chains
  std::vector<int> joint_nodes;           // per skeleton joint, its node
  std::vector<int> skeleton_joint;        // per skin joint (skin.joints order), its skeleton joint
  std::vector<glm::vec3> rest_positions;  // per skeleton joint, m, character frame
  std::vector<glm::dmat4> rest_from_bind; // per skin joint: World_j · IBM_j, file units
};

// Skin `skin` of `model` posed by `pose`, scaled by `units` (metres per file unit). The
// skeleton is called `name`. Throws InputError (naming `source`) on a skin with no joints or
// more than kMaxGltfJoints, a joint node that does not exist or is listed twice, or inverse
// bind matrices that are not one MAT4 of floats per joint.
GltfSkin read_gltf_skin(const tinygltf::Model& model, int skin, const NodePose& pose, float units,
                        const std::string& name, const std::string& source);

}  // namespace crowd::assets
