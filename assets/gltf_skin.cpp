#include "assets/gltf_skin.h"

#include <algorithm>
#include <map>
#include <set>

#include <glm/geometric.hpp>
#include <glm/gtc/type_ptr.hpp>

#include "assets/gltf_accessors.h"
#include "retarget/scene/input_error.h"

namespace crowd::assets {
namespace {

using retarget::InputError;

// A tenth of the longest bone meeting at a joint is a capsule that reads as a limb without
// swallowing its neighbours; 1 cm keeps a joint between coincident ones visible.
constexpr float kRadiusPerBoneLength = 0.1f;
constexpr float kMinRadius = 0.01f;

std::string skin_where(const std::string& source, int skin) {
  std::string where = source;
  where.append(": skin ").append(std::to_string(skin));
  return where;
}

// Per skin joint, the skin joint of its nearest ancestor node that is one, or -1.
std::vector<int> skin_parents(const std::vector<int>& joints, const NodePose& pose) {
  std::map<int, int> joint_of_node;
  for (std::size_t k = 0; k < joints.size(); ++k) joint_of_node[joints[k]] = static_cast<int>(k);
  std::vector<int> parents(joints.size(), -1);
  for (std::size_t k = 0; k < joints.size(); ++k)
    for (int node = pose.parents[static_cast<std::size_t>(joints[k])]; node >= 0;
         node = pose.parents[static_cast<std::size_t>(node)])
      if (const auto found = joint_of_node.find(node); found != joint_of_node.end()) {
        parents[k] = found->second;
        break;
      }
  return parents;
}

// Skin joints in an order where parents precede children: the skin's order, each joint moved
// after its ancestors when the skin lists it before them.
std::vector<int> parents_first(const std::vector<int>& parents) {
  std::vector<int> order;
  std::vector<bool> placed(parents.size(), false);
  std::vector<int> pending;
  for (std::size_t k = 0; k < parents.size(); ++k) {
    for (int j = static_cast<int>(k); j >= 0 && !placed[static_cast<std::size_t>(j)]; j = parents[static_cast<std::size_t>(j)])
      pending.push_back(j);
    for (auto it = pending.rbegin(); it != pending.rend(); ++it) {
      placed[static_cast<std::size_t>(*it)] = true;
      order.push_back(*it);
    }
    pending.clear();
  }
  return order;
}

std::vector<glm::dmat4> inverse_bind_matrices(const tinygltf::Model& model, const tinygltf::Skin& skin,
                                              const std::string& where, const std::string& source) {
  // Without inverse bind matrices the bind pose is the joints' own frames (the spec: identity).
  std::vector<glm::dmat4> matrices(skin.joints.size(), glm::dmat4(1.0));
  if (skin.inverseBindMatrices < 0) return matrices;
  const std::vector<float> values =
      read_float_accessor(model, skin.inverseBindMatrices, {source, where + " inverseBindMatrices", TINYGLTF_TYPE_MAT4}, false);
  if (values.size() < 16 * matrices.size())
    throw InputError(where + ": expected an inverse bind matrix per joint (" + std::to_string(matrices.size()) +
                     "), got " + std::to_string(values.size() / 16));
  for (std::size_t k = 0; k < matrices.size(); ++k) matrices[k] = glm::dmat4(glm::make_mat4(values.data() + 16 * k));
  return matrices;
}

std::string joint_name(const tinygltf::Model& model, int node) {
  const std::string& name = model.nodes[static_cast<std::size_t>(node)].name;
  if (!name.empty()) return name;
  std::string generated = "node";
  generated.append(std::to_string(node));
  return generated;
}

}  // namespace

GltfSkin read_gltf_skin(const tinygltf::Model& model, int skin_index, const NodePose& pose, float units,
                        const std::string& name, const std::string& source) {
  const std::string where = skin_where(source, skin_index);
  const tinygltf::Skin& skin = model.skins[static_cast<std::size_t>(skin_index)];
  if (skin.joints.empty()) throw InputError(where + ": expected at least one joint, got none");
  if (skin.joints.size() > kMaxGltfJoints)
    throw InputError(where + ": expected at most " + std::to_string(kMaxGltfJoints) + " joints (the GPU crowd's limit), got " +
                     std::to_string(skin.joints.size()));
  std::set<int> seen;
  for (const int node : skin.joints) {
    if (node < 0 || static_cast<std::size_t>(node) >= model.nodes.size())
      throw InputError(where + ": joint node " + std::to_string(node) + " does not exist (" +
                       std::to_string(model.nodes.size()) + " nodes)");
    if (!seen.insert(node).second) throw InputError(where + ": node " + std::to_string(node) + " is listed twice as a joint");
  }

  const std::vector<int> parents = skin_parents(skin.joints, pose);
  const std::vector<int> order = parents_first(parents);
  const std::vector<glm::dmat4> inverse_bind = inverse_bind_matrices(model, skin, where, source);

  GltfSkin result;
  result.skeleton.name = name;
  result.skeleton_joint.assign(skin.joints.size(), -1);
  for (std::size_t j = 0; j < order.size(); ++j) result.skeleton_joint[static_cast<std::size_t>(order[j])] = static_cast<int>(j);
  std::set<std::string> names;
  for (const int k : order) {
    const int node = skin.joints[static_cast<std::size_t>(k)];
    retarget::Joint joint;
    joint.name = joint_name(model, node);
    // Names must tell joints apart (a scene's chains name them); a repeated name gives way to the
    // node's, and that, when a joint before already has it as its own name, to the node's with a number.
    if (!names.insert(joint.name).second) {
      std::string by_node = "node";
      by_node.append(std::to_string(node));
      joint.name = by_node;
      for (int n = 2; !names.insert(joint.name).second; ++n) joint.name = by_node + "_" + std::to_string(n);
    }
    const int parent = parents[static_cast<std::size_t>(k)];
    // A second joint without an ancestor in the skin hangs off the first, so the skeleton has one root.
    joint.parent = parent >= 0 ? result.skeleton_joint[static_cast<std::size_t>(parent)] : (result.skeleton.joints.empty() ? -1 : 0);
    const glm::dvec3 world = glm::dvec3(pose.world[static_cast<std::size_t>(node)][3]) * static_cast<double>(units);
    result.rest_positions.push_back(glm::vec3(world));
    result.joint_nodes.push_back(node);
    result.skeleton.joints.push_back(std::move(joint));
  }

  std::vector<float> longest(order.size(), 0.0f);
  for (std::size_t j = 0; j < order.size(); ++j) {
    retarget::Joint& joint = result.skeleton.joints[j];
    if (joint.parent < 0) {
      joint.rest_offset = result.rest_positions[j];
      continue;
    }
    joint.rest_offset = result.rest_positions[j] - result.rest_positions[static_cast<std::size_t>(joint.parent)];
    const float length = glm::length(joint.rest_offset);
    longest[j] = std::max(longest[j], length);
    longest[static_cast<std::size_t>(joint.parent)] = std::max(longest[static_cast<std::size_t>(joint.parent)], length);
  }
  for (std::size_t j = 0; j < order.size(); ++j)
    result.skeleton.joints[j].radius = std::max(kMinRadius, kRadiusPerBoneLength * longest[j]);

  result.rest_from_bind.resize(skin.joints.size());
  for (std::size_t k = 0; k < skin.joints.size(); ++k)
    result.rest_from_bind[k] = pose.world[static_cast<std::size_t>(skin.joints[k])] * inverse_bind[k];
  return result;
}

}  // namespace crowd::assets
