// The loader on small characters built in tests/assets/gltf_test_model.h, where every expected
// value can be worked out by hand: joint order and remapping, the bind pose skinned into a rest
// pose that differs from it, units, normals, colours, textures and merged primitives.
#include "assets/gltf_character.h"

#include <glm/geometric.hpp>
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "tests/assets/gltf_test_model.h"

namespace crowd::assets {
namespace {

using testing::add_accessor;
using testing::chain_character;
using testing::write_glb;

void expect_near(const glm::vec3& actual, const glm::vec3& expected, const char* what) {
  EXPECT_LT(glm::distance(actual, expected), 1e-5f) << what << ": (" << actual.x << ", " << actual.y << ", " << actual.z
                                                     << ") vs (" << expected.x << ", " << expected.y << ", " << expected.z << ")";
}

TEST(GltfCharacter, AChainBecomesASkeletonOfOffsetsBetweenWorldPositions) {
  const GltfCharacter character = load_gltf_character(write_glb(chain_character(3), "chain.glb"));
  const auto& joints = character.skeleton.joints;
  ASSERT_EQ(joints.size(), 3u);
  EXPECT_EQ(character.skeleton.name, "chain");
  EXPECT_EQ(joints[0].name, "j1");
  EXPECT_EQ(joints[2].name, "j3");
  EXPECT_EQ(joints[0].parent, -1);
  EXPECT_EQ(joints[1].parent, 0);
  EXPECT_EQ(joints[2].parent, 1);
  EXPECT_THAT(character.joint_nodes, ::testing::ElementsAre(1, 2, 3));
  for (int j = 0; j < 3; ++j) {
    expect_near(joints[static_cast<std::size_t>(j)].rest_offset, {0.0f, 1.0f, 0.0f}, "offset");
    expect_near(character.rest_positions[static_cast<std::size_t>(j)], {0.0f, static_cast<float>(j + 1), 0.0f}, "rest");
    EXPECT_FLOAT_EQ(joints[static_cast<std::size_t>(j)].radius, 0.1f);  // a tenth of the 1 m bones
  }
  EXPECT_TRUE(character.skeleton.chains.empty());
  EXPECT_EQ(character.base_color_texture.width, 0);
}

TEST(GltfCharacter, RadiiAreATenthOfTheLongestBoneAndAtLeastOneCentimetre) {
  tinygltf::Model model = chain_character(3);
  model.nodes[3].translation = {0.0, 0.05, 0.0};  // a 5 cm bone from j2 to j3
  const GltfCharacter character = load_gltf_character(write_glb(model, "short.glb"), 0.5f);
  EXPECT_FLOAT_EQ(character.skeleton.joints[0].radius, 0.05f);  // the 0.5 m bone to j2
  EXPECT_FLOAT_EQ(character.skeleton.joints[1].radius, 0.05f);  // the longer of its two bones
  EXPECT_FLOAT_EQ(character.skeleton.joints[2].radius, 0.01f);  // 2.5 mm, raised to 1 cm
}

TEST(GltfCharacter, ASkinListingChildrenFirstIsReorderedAndItsVerticesRemapped) {
  tinygltf::Model model = chain_character(3);
  // Skin order j3, j1, j2; the inverse bind matrices and joint indices follow it.
  model.skins[0].joints = {3, 1, 2};
  const std::vector<float> inverse_bind = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, -3, 0, 1,
                                           1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, -1, 0, 1,
                                           1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, -2, 0, 1};
  model.skins[0].inverseBindMatrices = add_accessor(model, inverse_bind, TINYGLTF_TYPE_MAT4, TINYGLTF_COMPONENT_TYPE_FLOAT);
  const std::vector<std::uint16_t> joints = {1, 0, 0, 0, 2, 0, 0, 0, 0, 0, 0, 0};  // vertex k at joint k + 1
  model.meshes[0].primitives[0].attributes["JOINTS_0"] =
      add_accessor(model, joints, TINYGLTF_TYPE_VEC4, TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT);
  const GltfCharacter character = load_gltf_character(write_glb(model, "reordered.glb"));
  EXPECT_THAT(character.joint_nodes, ::testing::ElementsAre(1, 2, 3));
  EXPECT_EQ(character.skeleton.joints[2].name, "j3");
  EXPECT_EQ(character.skeleton.joints[2].parent, 1);
  ASSERT_EQ(character.vertices.size(), 3u);
  for (std::size_t v = 0; v < 3; ++v) EXPECT_EQ(character.vertices[v].joints[0], v) << "vertex " << v;
  expect_near(character.vertices[2].position, {0.1f, 3.0f, 0.0f}, "vertex 2 stays where its joint binds it");
}

// The default pose bends j1 by 90° about +Z; the bind pose (the inverse bind matrices) is the
// upright chain. A vertex bound to j2 at (0, 2, 0) in the bind pose moves with j2 to
// (0, 1, 0) + Rz(90°) (0, 1, 0) = (-1, 1, 0); one bound to j1, 0.1 along +X, to (0, 1.1, 0).
TEST(GltfCharacter, TheBindPoseIsSkinnedIntoTheRestPoseAndScaledByUnits) {
  tinygltf::Model model = chain_character(3);
  const double half = std::sqrt(0.5);
  model.nodes[1].rotation = {0.0, 0.0, half, half};
  const std::vector<float> normals = {1, 0, 0, 1, 0, 0, 0, 0, 1};
  model.meshes[0].primitives[0].attributes["NORMAL"] = add_accessor(model, normals, TINYGLTF_TYPE_VEC3, TINYGLTF_COMPONENT_TYPE_FLOAT);
  const float units = 0.5f;
  const GltfCharacter character = load_gltf_character(write_glb(model, "bent.glb"), units);
  expect_near(character.rest_positions[1], glm::vec3(-1.0f, 1.0f, 0.0f) * units, "j2");
  expect_near(character.rest_positions[2], glm::vec3(-2.0f, 1.0f, 0.0f) * units, "j3");
  expect_near(character.skeleton.joints[1].rest_offset, glm::vec3(-1.0f, 0.0f, 0.0f) * units, "j2 offset");
  ASSERT_EQ(character.vertices.size(), 3u);
  expect_near(character.vertices[0].position, glm::vec3(0.0f, 1.1f, 0.0f) * units, "vertex 0");
  expect_near(character.vertices[1].position, glm::vec3(-1.0f, 1.0f, 0.0f) * units, "vertex 1");
  expect_near(character.vertices[2].position, glm::vec3(-2.0f, 1.1f, 0.0f) * units, "vertex 2");
  expect_near(character.vertices[0].normal, {0.0f, 1.0f, 0.0f}, "normal 0 turns with j1");
  expect_near(character.vertices[2].normal, {0.0f, 0.0f, 1.0f}, "normal 2 lies on the axis");
}

TEST(GltfCharacter, WeightsAreNormalisedAndBlendTheirJoints) {
  tinygltf::Model model = chain_character(3);
  model.nodes[1].translation = {0.0, 1.0, 2.0};  // the whole chain 2 forward of its bind pose
  const std::vector<std::uint16_t> joints = {0, 1, 0, 0, 1, 2, 0, 0, 2, 0, 0, 0};
  const std::vector<std::uint8_t> weights = {100, 100, 0, 0, 51, 204, 0, 0, 255, 0, 0, 0};  // normalised bytes
  auto& attributes = model.meshes[0].primitives[0].attributes;
  attributes["JOINTS_0"] = add_accessor(model, joints, TINYGLTF_TYPE_VEC4, TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT);
  attributes["WEIGHTS_0"] = add_accessor(model, weights, TINYGLTF_TYPE_VEC4, TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE);
  model.accessors.back().normalized = true;
  const GltfCharacter character = load_gltf_character(write_glb(model, "weights.glb"));
  EXPECT_FLOAT_EQ(character.vertices[0].weights.x, 0.5f);
  EXPECT_FLOAT_EQ(character.vertices[0].weights.y, 0.5f);
  EXPECT_NEAR(character.vertices[1].weights.x, 0.2f, 1e-6f);
  EXPECT_NEAR(character.vertices[1].weights.y, 0.8f, 1e-6f);
  EXPECT_FLOAT_EQ(character.vertices[2].weights.x, 1.0f);
  // Every joint moved the same way, so every blend moves the vertex by (0, 0, 2).
  expect_near(character.vertices[1].position, {0.0f, 2.0f, 2.0f}, "vertex 1");
}

TEST(GltfCharacter, WithoutNormalsEachTriangleGetsItsFaceNormal) {
  const GltfCharacter character = load_gltf_character(write_glb(chain_character(3), "flat.glb"));
  ASSERT_EQ(character.vertices.size(), 3u);
  // (0.1, 1, 0), (0, 2, 0), (0.1, 3, 0): counter-clockwise seen from -Z.
  for (const SkinnedVertex& vertex : character.vertices) expect_near(vertex.normal, {0.0f, 0.0f, -1.0f}, "normal");
}

TEST(GltfCharacter, MergesPrimitivesWithTheirMaterialsColoursAndTheFirstTexture) {
  tinygltf::Model model = chain_character(3);
  model.meshes[0].primitives.push_back(model.meshes[0].primitives[0]);
  model.meshes[0].primitives[0].material = 0;
  model.meshes[0].primitives[1].material = 1;
  model.meshes[0].primitives[1].indices = -1;  // indices generated: 0, 1, 2
  model.materials.resize(2);
  model.materials[0].pbrMetallicRoughness.baseColorFactor = {0.25, 0.5, 0.75, 1.0};
  model.materials[1].pbrMetallicRoughness.baseColorTexture.index = 0;
  tinygltf::Image image;
  image.width = 2;
  image.height = 1;
  image.component = 4;
  image.bits = 8;
  image.pixel_type = TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE;
  image.mimeType = "image/png";
  image.image = {255, 0, 0, 255, 10, 20, 30, 40};
  model.images.push_back(image);
  model.textures.emplace_back().source = 0;
  const GltfCharacter character = load_gltf_character(write_glb(model, "two_primitives.glb"));
  ASSERT_EQ(character.vertices.size(), 6u);
  EXPECT_THAT(character.indices, ::testing::ElementsAre(0, 1, 2, 3, 4, 5));
  EXPECT_EQ(character.vertices[0].color, glm::vec4(0.25f, 0.5f, 0.75f, 1.0f));
  EXPECT_EQ(character.vertices[3].color, glm::vec4(1.0f));
  EXPECT_EQ(character.base_color_texture.width, 2);
  EXPECT_EQ(character.base_color_texture.height, 1);
  EXPECT_THAT(character.base_color_texture.pixels, ::testing::ElementsAre(255, 0, 0, 255, 10, 20, 30, 40));
}

TEST(GltfCharacter, UnnamedAndRepeatedNamesBecomeNodeNames) {
  tinygltf::Model model = chain_character(3);
  model.nodes[1].name.clear();
  model.nodes[3].name = "j2";
  const GltfCharacter character = load_gltf_character(write_glb(model, "names.glb"));
  EXPECT_EQ(character.skeleton.joints[0].name, "node1");
  EXPECT_EQ(character.skeleton.joints[1].name, "j2");
  EXPECT_EQ(character.skeleton.joints[2].name, "node3");
}

// A joint whose parent node is not in the skin hangs off the nearest ancestor that is; a second
// root off the first joint.
TEST(GltfCharacter, JointsHangOffTheirNearestJointAncestor) {
  tinygltf::Model model = chain_character(4);
  model.skins[0].joints = {1, 3, 4};  // j2 (node 2) left out: j3 hangs off j1
  std::vector<float> inverse_bind;
  for (const float height : {1.0f, 3.0f, 4.0f}) {
    const std::vector<float> matrix = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, -height, 0, 1};
    inverse_bind.insert(inverse_bind.end(), matrix.begin(), matrix.end());
  }
  model.skins[0].inverseBindMatrices = add_accessor(model, inverse_bind, TINYGLTF_TYPE_MAT4, TINYGLTF_COMPONENT_TYPE_FLOAT);
  const std::vector<std::uint16_t> joints = {0, 0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 2, 0, 0, 0};
  model.meshes[0].primitives[0].attributes["JOINTS_0"] =
      add_accessor(model, joints, TINYGLTF_TYPE_VEC4, TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT);
  const GltfCharacter character = load_gltf_character(write_glb(model, "gap.glb"));
  ASSERT_EQ(character.skeleton.joints.size(), 3u);
  EXPECT_EQ(character.skeleton.joints[1].name, "j3");
  EXPECT_EQ(character.skeleton.joints[1].parent, 0);
  expect_near(character.skeleton.joints[1].rest_offset, {0.0f, 2.0f, 0.0f}, "j1 to j3");

  tinygltf::Model two_roots = chain_character(2);
  two_roots.nodes[1].children.clear();  // j2 becomes a second root, beside j1
  two_roots.scenes[0].nodes.push_back(2);
  const GltfCharacter split = load_gltf_character(write_glb(two_roots, "two_roots.glb"));
  EXPECT_EQ(split.skeleton.joints[1].parent, 0);
  expect_near(split.rest_positions[1], {0.0f, 1.0f, 0.0f}, "j2 is a root at its own translation");
}

TEST(GltfCharacter, ASkinWithoutInverseBindMatricesIsBoundInItsJointsFrames) {
  tinygltf::Model model = chain_character(3);
  model.skins[0].inverseBindMatrices = -1;
  const GltfCharacter character = load_gltf_character(write_glb(model, "no_ibm.glb"));
  // Vertex 1 at (0, 2, 0) in j2's frame, which sits at (0, 2, 0): (0, 4, 0).
  expect_near(character.vertices[1].position, {0.0f, 4.0f, 0.0f}, "vertex 1");
}

}  // namespace
}  // namespace crowd::assets
