#include "assets/gltf_nodes.h"

#include <glm/gtc/quaternion.hpp>
#include <glm/gtc/type_ptr.hpp>
#include <glm/gtx/transform.hpp>

#include "retarget/scene/input_error.h"

namespace crowd::assets {
namespace {

[[noreturn]] void fail(const std::string& source, std::size_t node, const std::string& message) {
  throw retarget::InputError(source + ": node " + std::to_string(node) + ": " + message);
}

void expect_length(const std::vector<double>& values, std::size_t length, const char* field, const std::string& source,
                   std::size_t node) {
  if (!values.empty() && values.size() != length)
    fail(source, node, std::string(field) + ": expected " + std::to_string(length) + " numbers, got " +
                           std::to_string(values.size()));
}

glm::dmat4 local_transform(const tinygltf::Node& node, const std::string& source, std::size_t index) {
  if (!node.matrix.empty()) {
    expect_length(node.matrix, 16, "matrix", source, index);
    return glm::make_mat4(node.matrix.data());  // column-major in both glTF and glm
  }
  expect_length(node.translation, 3, "translation", source, index);
  expect_length(node.rotation, 4, "rotation", source, index);
  expect_length(node.scale, 3, "scale", source, index);
  const glm::dvec3 t = node.translation.empty() ? glm::dvec3(0.0) : glm::make_vec3(node.translation.data());
  const glm::dvec3 s = node.scale.empty() ? glm::dvec3(1.0) : glm::make_vec3(node.scale.data());
  // Exporters write unit quaternions rounded to float; normalising keeps R a rotation.
  const glm::dquat r = node.rotation.empty()
                           ? glm::dquat(1.0, 0.0, 0.0, 0.0)
                           : glm::normalize(glm::dquat(node.rotation[3], node.rotation[0], node.rotation[1], node.rotation[2]));
  return glm::translate(t) * glm::mat4_cast(r) * glm::scale(s);
}

}  // namespace

NodePose default_node_pose(const tinygltf::Model& model, const std::string& source) {
  const std::size_t count = model.nodes.size();
  NodePose pose{std::vector<int>(count, -1), std::vector<glm::dmat4>(count)};
  for (std::size_t i = 0; i < count; ++i)
    for (const int child : model.nodes[i].children) {
      if (child < 0 || static_cast<std::size_t>(child) >= count)
        fail(source, i, "child " + std::to_string(child) + " does not exist (" + std::to_string(count) + " nodes)");
      int& parent = pose.parents[static_cast<std::size_t>(child)];
      if (parent != -1)
        fail(source, static_cast<std::size_t>(child),
             "is a child of both node " + std::to_string(parent) + " and node " + std::to_string(i) +
                 "; a node has at most one parent");
      parent = static_cast<int>(i);
    }

  // Each node's world transform, parents first: walk up to a node already done (or a root), then
  // back down. A walk longer than the node count has gone round a cycle.
  std::vector<bool> done(count, false);
  std::vector<std::size_t> path;
  for (std::size_t i = 0; i < count; ++i) {
    path.clear();
    for (std::size_t node = i; !done[node];) {
      path.push_back(node);
      if (path.size() > count) fail(source, i, "is its own ancestor (the node hierarchy has a cycle)");
      if (pose.parents[node] < 0) break;
      node = static_cast<std::size_t>(pose.parents[node]);
    }
    for (auto it = path.rbegin(); it != path.rend(); ++it) {
      const glm::dmat4 local = local_transform(model.nodes[*it], source, *it);
      const int parent = pose.parents[*it];
      pose.world[*it] = parent < 0 ? local : pose.world[static_cast<std::size_t>(parent)] * local;
      done[*it] = true;
    }
  }
  return pose;
}

}  // namespace crowd::assets
