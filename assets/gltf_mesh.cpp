#include "assets/gltf_mesh.h"

#include <cmath>
#include <numeric>
#include <optional>

#include <glm/geometric.hpp>
#include <glm/mat3x3.hpp>
#include <glm/matrix.hpp>

#include "assets/gltf_accessors.h"
#include "retarget/scene/input_error.h"

namespace crowd::assets {
namespace {

using retarget::InputError;

// One primitive's attributes, read and checked against each other.
struct PrimitiveData {
  std::vector<float> positions, normals, uvs, weights;
  std::vector<std::uint32_t> joints, indices;
  std::size_t count = 0;
};

std::optional<int> attribute(const tinygltf::Primitive& primitive, const char* name) {
  const auto found = primitive.attributes.find(name);
  if (found == primitive.attributes.end()) return std::nullopt;
  return found->second;
}

std::string describe(const std::string& where, const char* attribute_name) {
  std::string what = attribute_name;
  what.append(" of ").append(where);
  return what;
}

PrimitiveData read_primitive(const tinygltf::Model& model, const tinygltf::Primitive& primitive, const std::string& where,
                             const std::string& source) {
  // glTF's default mode (-1 here: absent) is TRIANGLES.
  if (primitive.mode != -1 && primitive.mode != TINYGLTF_MODE_TRIANGLES)
    throw InputError(source + ": " + where + ": expected mode TRIANGLES (4), got mode " + std::to_string(primitive.mode));
  PrimitiveData data;
  const auto position = attribute(primitive, "POSITION");
  if (!position) throw InputError(source + ": " + where + ": expected a POSITION attribute, got none");
  const auto joints = attribute(primitive, "JOINTS_0");
  const auto weights = attribute(primitive, "WEIGHTS_0");
  if (!joints || !weights)
    throw InputError(source + ": " + where + ": expected JOINTS_0 and WEIGHTS_0 (every vertex of a skinned mesh names its joints), got " +
                     (joints ? "no WEIGHTS_0" : weights ? "no JOINTS_0" : "neither"));
  data.positions = read_float_accessor(model, *position, {source, describe(where, "POSITION"), TINYGLTF_TYPE_VEC3}, false);
  data.count = data.positions.size() / 3;
  data.joints = read_unsigned_accessor(model, *joints, {source, describe(where, "JOINTS_0"), TINYGLTF_TYPE_VEC4});
  data.weights = read_float_accessor(model, *weights, {source, describe(where, "WEIGHTS_0"), TINYGLTF_TYPE_VEC4}, true);
  if (const auto normal = attribute(primitive, "NORMAL"))
    data.normals = read_float_accessor(model, *normal, {source, describe(where, "NORMAL"), TINYGLTF_TYPE_VEC3}, false);
  if (const auto uv = attribute(primitive, "TEXCOORD_0"))
    data.uvs = read_float_accessor(model, *uv, {source, describe(where, "TEXCOORD_0"), TINYGLTF_TYPE_VEC2}, true);
  const auto expect_count = [&](const std::vector<float>& values, std::size_t components, const char* name) {
    if (!values.empty() && values.size() != data.count * components)
      throw InputError(source + ": " + where + ": " + name + " has " + std::to_string(values.size() / components) +
                       " elements, expected one per vertex (POSITION has " + std::to_string(data.count) + ")");
  };
  expect_count(data.normals, 3, "NORMAL");
  expect_count(data.uvs, 2, "TEXCOORD_0");
  expect_count(data.weights, 4, "WEIGHTS_0");
  if (data.joints.size() != data.count * 4)
    throw InputError(source + ": " + where + ": JOINTS_0 has " + std::to_string(data.joints.size() / 4) +
                     " elements, expected one per vertex (POSITION has " + std::to_string(data.count) + ")");

  if (primitive.indices >= 0) {
    data.indices = read_unsigned_accessor(model, primitive.indices, {source, describe(where, "indices"), TINYGLTF_TYPE_SCALAR});
  } else {
    data.indices.resize(data.count);
    std::iota(data.indices.begin(), data.indices.end(), 0u);
  }
  if (data.indices.size() % 3 != 0)
    throw InputError(source + ": " + where + ": expected a multiple of 3 indices (triangles), got " +
                     std::to_string(data.indices.size()));
  for (std::size_t i = 0; i < data.indices.size(); ++i)
    if (data.indices[i] >= data.count)
      throw InputError(source + ": " + where + ": index " + std::to_string(data.indices[i]) + " (indices[" + std::to_string(i) +
                       "]) is out of range: the primitive has " + std::to_string(data.count) + " vertices");
  return data;
}

// Vertex v of `data`, skinned from the bind pose into the rest pose: weights normalised, joints
// remapped to skeleton joints.
SkinnedVertex rest_vertex(const PrimitiveData& data, std::size_t v, const GltfSkin& skin, float units, const glm::vec4& color,
                          const std::string& where) {
  SkinnedVertex vertex;
  vertex.color = color;
  float sum = 0.0f;
  for (std::size_t c = 0; c < 4; ++c) {
    const float w = data.weights[v * 4 + c];
    // The GPU skins with the weights as the CPU does only if none is negative.
    if (!(w >= 0.0f) || !std::isfinite(w))
      throw InputError(where + ": vertex " + std::to_string(v) + ": expected WEIGHTS_0 of at least 0, got " + std::to_string(w));
    sum += w;
  }
  if (!(sum > 0.0f) || !std::isfinite(sum))
    throw InputError(where + ": vertex " + std::to_string(v) + ": expected WEIGHTS_0 summing to more than 0, got " +
                     std::to_string(sum));
  glm::dmat4 blend(0.0);
  for (std::size_t c = 0; c < 4; ++c) {
    const std::uint32_t joint = data.joints[v * 4 + c];
    if (joint >= skin.skeleton_joint.size())
      throw InputError(where + ": vertex " + std::to_string(v) + ": joint index " + std::to_string(joint) +
                       " is out of range: the skin has " + std::to_string(skin.skeleton_joint.size()) + " joints");
    const float weight = data.weights[v * 4 + c] / sum;
    vertex.joints[c] = static_cast<std::uint8_t>(skin.skeleton_joint[joint]);
    vertex.weights[static_cast<glm::length_t>(c)] = weight;
    blend += static_cast<double>(weight) * skin.rest_from_bind[joint];
  }
  const glm::dvec4 bind(data.positions[v * 3], data.positions[v * 3 + 1], data.positions[v * 3 + 2], 1.0);
  vertex.position = glm::vec3(glm::dvec3(blend * bind) * static_cast<double>(units));
  if (!data.normals.empty()) {
    const glm::dmat3 linear(blend);
    // Normals transform by the inverse transpose; a degenerate blend leaves them as written.
    const glm::dmat3 normal_matrix = std::abs(glm::determinant(linear)) > 1e-300 ? glm::transpose(glm::inverse(linear)) : glm::dmat3(1.0);
    const glm::dvec3 normal =
        normal_matrix * glm::dvec3(data.normals[v * 3], data.normals[v * 3 + 1], data.normals[v * 3 + 2]);
    if (glm::length(normal) > 0.0) vertex.normal = glm::vec3(glm::normalize(normal));
  }
  if (!data.uvs.empty()) vertex.uv = {data.uvs[v * 2], data.uvs[v * 2 + 1]};
  return vertex;
}

// Without normals each triangle gets its own three vertices with the triangle's face normal.
void make_flat(std::vector<SkinnedVertex>& vertices, std::vector<std::uint32_t>& indices) {
  std::vector<SkinnedVertex> flat;
  flat.reserve(indices.size());
  for (std::size_t t = 0; t + 2 < indices.size(); t += 3) {
    SkinnedVertex a = vertices[indices[t]], b = vertices[indices[t + 1]], c = vertices[indices[t + 2]];
    const glm::vec3 n = glm::cross(b.position - a.position, c.position - a.position);
    const glm::vec3 normal = glm::length(n) > 0.0f ? glm::normalize(n) : glm::vec3(0.0f, 1.0f, 0.0f);
    a.normal = b.normal = c.normal = normal;
    flat.insert(flat.end(), {a, b, c});
  }
  vertices = std::move(flat);
  std::iota(indices.begin(), indices.end(), 0u);
}

}  // namespace

GltfMesh read_gltf_mesh(const tinygltf::Model& model, const std::vector<int>& mesh_nodes, const GltfSkin& skin, float units,
                        const std::string& source) {
  GltfMesh mesh;
  for (const int node : mesh_nodes) {
    const int mesh_index = model.nodes[static_cast<std::size_t>(node)].mesh;
    if (mesh_index < 0 || static_cast<std::size_t>(mesh_index) >= model.meshes.size())
      throw InputError(source + ": node " + std::to_string(node) + ": mesh " + std::to_string(mesh_index) + " does not exist");
    const tinygltf::Mesh& gltf_mesh = model.meshes[static_cast<std::size_t>(mesh_index)];
    for (std::size_t p = 0; p < gltf_mesh.primitives.size(); ++p) {
      const tinygltf::Primitive& primitive = gltf_mesh.primitives[p];
      std::string where = "mesh ";
      where.append(std::to_string(mesh_index)).append(" primitive ").append(std::to_string(p));
      const PrimitiveData data = read_primitive(model, primitive, where, source);

      glm::vec4 color(1.0f);
      if (primitive.material >= 0) {
        if (static_cast<std::size_t>(primitive.material) >= model.materials.size())
          throw InputError(source + ": " + where + ": material " + std::to_string(primitive.material) + " does not exist");
        const auto& pbr = model.materials[static_cast<std::size_t>(primitive.material)].pbrMetallicRoughness;
        if (pbr.baseColorFactor.size() == 4)
          color = glm::vec4(glm::dvec4(pbr.baseColorFactor[0], pbr.baseColorFactor[1], pbr.baseColorFactor[2], pbr.baseColorFactor[3]));
        if (pbr.baseColorTexture.index >= 0 && mesh.textured_material < 0) mesh.textured_material = primitive.material;
      }

      std::vector<SkinnedVertex> vertices;
      vertices.reserve(data.count);
      std::string vertex_where = source;
      vertex_where.append(": ").append(where);
      for (std::size_t v = 0; v < data.count; ++v) vertices.push_back(rest_vertex(data, v, skin, units, color, vertex_where));
      std::vector<std::uint32_t> indices = data.indices;
      if (data.normals.empty()) make_flat(vertices, indices);

      const auto base = static_cast<std::uint32_t>(mesh.vertices.size());
      for (const std::uint32_t index : indices) mesh.indices.push_back(base + index);
      mesh.vertices.insert(mesh.vertices.end(), vertices.begin(), vertices.end());
    }
  }
  return mesh;
}

}  // namespace crowd::assets
