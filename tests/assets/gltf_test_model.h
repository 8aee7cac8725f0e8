// Small glTF characters built in code for the loader's tests, written as .glb files: a chain of
// joints standing on +Y and a skinned mesh, each piece adjustable before writing, so a test can
// break exactly one thing.
#pragma once
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <tiny_gltf.h>

namespace crowd::assets::testing {

// Appends `values` to buffer 0 as a new buffer view and returns an accessor over it.
template <typename T>
int add_accessor(tinygltf::Model& model, const std::vector<T>& values, int type, int component_type) {
  if (model.buffers.empty()) model.buffers.emplace_back();
  std::vector<unsigned char>& data = model.buffers[0].data;
  while (data.size() % 4 != 0) data.push_back(0);
  tinygltf::BufferView view;
  view.buffer = 0;
  view.byteOffset = data.size();
  view.byteLength = values.size() * sizeof(T);
  data.resize(data.size() + view.byteLength);
  std::memcpy(data.data() + view.byteOffset, values.data(), view.byteLength);
  model.bufferViews.push_back(view);
  tinygltf::Accessor accessor;
  accessor.bufferView = static_cast<int>(model.bufferViews.size()) - 1;
  accessor.byteOffset = 0;
  accessor.type = type;
  accessor.componentType = component_type;
  accessor.count = values.size() / static_cast<std::size_t>(tinygltf::GetNumComponentsInType(static_cast<std::uint32_t>(type)));
  model.accessors.push_back(accessor);
  return static_cast<int>(model.accessors.size()) - 1;
}

// Node 0: the mesh node (mesh 0, skin 0). Nodes 1 … `joints`: a chain up +Y, joint 1 at
// (0, 1, 0) and each next one 1 above its parent, named "j1" … in the skin in that order. The
// bind pose is the default pose (each inverse bind matrix undoes its joint's world transform).
// The mesh: vertex k - 1 at joint k, 0.1 along +X for odd k, bound wholly to skin joint k - 1;
// triangles (k, k + 1, k + 2), or one degenerate triangle when there are fewer than 3 joints.
// No normals, texture coordinates or material.
inline tinygltf::Model chain_character(int joints) {
  tinygltf::Model model;
  model.asset.version = "2.0";
  model.nodes.resize(static_cast<std::size_t>(joints) + 1);
  model.nodes[0].mesh = 0;
  model.nodes[0].skin = 0;
  tinygltf::Skin skin;
  std::vector<float> inverse_bind;
  for (int j = 1; j <= joints; ++j) {
    tinygltf::Node& node = model.nodes[static_cast<std::size_t>(j)];
    node.name = "j";
    node.name.append(std::to_string(j));
    node.translation = {0.0, 1.0, 0.0};
    if (j < joints) node.children = {j + 1};
    skin.joints.push_back(j);
    const float height = static_cast<float>(j);
    const std::vector<float> matrix = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, -height, 0, 1};
    inverse_bind.insert(inverse_bind.end(), matrix.begin(), matrix.end());
  }
  skin.inverseBindMatrices = add_accessor(model, inverse_bind, TINYGLTF_TYPE_MAT4, TINYGLTF_COMPONENT_TYPE_FLOAT);
  model.skins.push_back(skin);

  std::vector<float> positions;
  std::vector<std::uint16_t> joint_indices;
  std::vector<float> weights;
  std::vector<std::uint16_t> indices;
  for (int j = 1; j <= joints; ++j) {
    const float y = static_cast<float>(j);
    positions.insert(positions.end(), {j % 2 == 1 ? 0.1f : 0.0f, y, 0.0f});
    joint_indices.insert(joint_indices.end(), {static_cast<std::uint16_t>(j - 1), 0, 0, 0});
    weights.insert(weights.end(), {1.0f, 0.0f, 0.0f, 0.0f});
  }
  for (int j = 0; j + 2 < joints; ++j)
    indices.insert(indices.end(), {static_cast<std::uint16_t>(j), static_cast<std::uint16_t>(j + 1), static_cast<std::uint16_t>(j + 2)});
  if (indices.empty()) indices = {0, 0, 0};
  tinygltf::Primitive primitive;
  primitive.mode = TINYGLTF_MODE_TRIANGLES;
  primitive.attributes["POSITION"] = add_accessor(model, positions, TINYGLTF_TYPE_VEC3, TINYGLTF_COMPONENT_TYPE_FLOAT);
  primitive.attributes["JOINTS_0"] = add_accessor(model, joint_indices, TINYGLTF_TYPE_VEC4, TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT);
  primitive.attributes["WEIGHTS_0"] = add_accessor(model, weights, TINYGLTF_TYPE_VEC4, TINYGLTF_COMPONENT_TYPE_FLOAT);
  primitive.indices = add_accessor(model, indices, TINYGLTF_TYPE_SCALAR, TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT);
  model.meshes.emplace_back().primitives.push_back(primitive);

  tinygltf::Scene scene;
  scene.nodes = {0, 1};
  model.scenes.push_back(scene);
  model.defaultScene = 0;
  return model;
}

// Writes `model` as a .glb called `name` in a fresh folder for this test and returns its path.
inline std::filesystem::path write_glb(const tinygltf::Model& model, const std::string& name) {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  const std::filesystem::path folder =
      std::filesystem::temp_directory_path() / "crowd_gltf_tests" / (std::string(info->test_suite_name()) + "." + info->name());
  std::filesystem::create_directories(folder);
  const std::filesystem::path path = folder / name;
  tinygltf::TinyGLTF writer;
  EXPECT_TRUE(writer.WriteGltfSceneToFile(&model, path.string(), true, true, false, true)) << path;
  return path;
}

}  // namespace crowd::assets::testing
