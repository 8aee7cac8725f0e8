// The loader on the glTF sample characters in the shared data: counts checked against the files'
// own accessors (read with tinygltf here), rest positions against a world transform computed
// here from each node's TRS, and the rest mesh's shape against what the models are.
#include <algorithm>
#include <filesystem>
#include <functional>

#include <glm/common.hpp>
#include <glm/geometric.hpp>
#include <glm/gtc/quaternion.hpp>
#include <glm/mat4x4.hpp>
#include <gtest/gtest.h>
#include <tiny_gltf.h>

#include "assets/gltf_character.h"

namespace crowd::assets {
namespace {

namespace fs = std::filesystem;

const fs::path kCharacters = fs::path(CROWD_SHARED_DATA_DIR) / "characters";

struct Sample {
  const char* file;
  float units;               // as a scene would give it
  std::size_t joints;
  int texture_width, texture_height;
  float min_height, max_height;  // m, the rest mesh's extent along +Y
  const char* first_joint;       // the root's name
};

// Expected values from the models' READMEs and a look at their JSON: CesiumMan and RiggedFigure
// are one 19-joint rig of a 1.5 m man (unnamed nodes); RiggedSimple a 9-unit cylinder of two
// joints; the Fox 24 named joints in centimetre-sized units.
const Sample kSamples[] = {
    {"CesiumMan.glb", 1.0f, 19, 1024, 1024, 1.45f, 1.55f, "node2"},
    {"RiggedFigure.glb", 1.0f, 19, 0, 0, 1.40f, 1.50f, "node2"},
    {"RiggedSimple.glb", 1.0f, 2, 0, 0, 9.0f, 9.3f, "node2"},
    {"Fox.glb", 0.01f, 24, 1024, 1024, 0.75f, 0.85f, "_rootJoint"},
};

void PrintTo(const Sample& sample, std::ostream* out) { *out << sample.file; }

tinygltf::Model read_model(const fs::path& path) {
  tinygltf::TinyGLTF loader;
  tinygltf::Model model;
  std::string error, warning;
  EXPECT_TRUE(loader.LoadBinaryFromFile(&model, &error, &warning, path.string())) << error;
  return model;
}

// World transforms of every node from its matrix or T · R · S, parents from the children lists.
std::vector<glm::mat4> world_transforms(const tinygltf::Model& model) {
  std::vector<glm::mat4> world(model.nodes.size(), glm::mat4(1.0f));
  const std::function<void(int, const glm::mat4&)> visit = [&](int index, const glm::mat4& parent) {
    const tinygltf::Node& node = model.nodes[static_cast<std::size_t>(index)];
    glm::mat4 local(1.0f);
    if (node.matrix.size() == 16) {
      for (int c = 0; c < 4; ++c)
        for (int r = 0; r < 4; ++r) local[c][r] = static_cast<float>(node.matrix[static_cast<std::size_t>(c * 4 + r)]);
    } else {
      if (node.translation.size() == 3)
        local[3] = glm::vec4(glm::vec3(node.translation[0], node.translation[1], node.translation[2]), 1.0f);
      if (node.rotation.size() == 4) {
        const glm::quat q(static_cast<float>(node.rotation[3]), static_cast<float>(node.rotation[0]),
                          static_cast<float>(node.rotation[1]), static_cast<float>(node.rotation[2]));
        local = local * glm::mat4_cast(q);
      }
      if (node.scale.size() == 3)
        for (int c = 0; c < 3; ++c) local[c] *= static_cast<float>(node.scale[static_cast<std::size_t>(c)]);
    }
    world[static_cast<std::size_t>(index)] = parent * local;
    for (const int child : node.children) visit(child, world[static_cast<std::size_t>(index)]);
  };
  for (const int root : model.scenes.at(0).nodes) visit(root, glm::mat4(1.0f));
  return world;
}

class SampleCharacter : public ::testing::TestWithParam<Sample> {
 protected:
  void SetUp() override {
    path_ = kCharacters / GetParam().file;
    if (!fs::exists(path_)) GTEST_SKIP() << "shared data absent: " << path_;
    model_ = read_model(path_);
    character_ = load_gltf_character(path_, GetParam().units);
  }
  fs::path path_;
  tinygltf::Model model_;
  GltfCharacter character_;
};

TEST_P(SampleCharacter, HasTheSkinsJointsParentsFirstNamedByTheirNodes) {
  const auto& joints = character_.skeleton.joints;
  ASSERT_EQ(joints.size(), GetParam().joints);
  ASSERT_EQ(character_.joint_nodes.size(), joints.size());
  EXPECT_EQ(joints[0].name, GetParam().first_joint);
  EXPECT_EQ(joints[0].parent, -1);
  const auto& skin_joints = model_.skins.at(0).joints;
  for (std::size_t j = 0; j < joints.size(); ++j) {
    const int node = character_.joint_nodes[j];
    EXPECT_NE(std::find(skin_joints.begin(), skin_joints.end(), node), skin_joints.end()) << "joint " << j;
    const std::string& node_name = model_.nodes.at(static_cast<std::size_t>(node)).name;
    std::string expected = node_name;
    if (expected.empty()) expected.append("node").append(std::to_string(node));
    EXPECT_EQ(joints[j].name, expected);
    if (j == 0) continue;
    EXPECT_GE(joints[j].parent, 0) << joints[j].name;
    EXPECT_LT(joints[j].parent, static_cast<int>(j)) << joints[j].name;
    // In these files every joint's parent node is itself a joint.
    const auto& parent_children = model_.nodes.at(static_cast<std::size_t>(character_.joint_nodes[static_cast<std::size_t>(joints[j].parent)])).children;
    EXPECT_NE(std::find(parent_children.begin(), parent_children.end(), node), parent_children.end()) << joints[j].name;
    EXPECT_GE(joints[j].radius, 0.01f);
  }
}

TEST_P(SampleCharacter, RestPositionsAreTheJointNodesWorldPositionsInMetres) {
  const std::vector<glm::mat4> world = world_transforms(model_);
  const std::vector<glm::vec3> from_offsets = character_.skeleton.rest_positions();
  ASSERT_EQ(character_.rest_positions.size(), character_.skeleton.joints.size());
  const float tolerance = 1e-4f * GetParam().max_height;
  for (std::size_t j = 0; j < character_.rest_positions.size(); ++j) {
    const glm::vec3 expected = glm::vec3(world[static_cast<std::size_t>(character_.joint_nodes[j])][3]) * GetParam().units;
    EXPECT_LT(glm::distance(character_.rest_positions[j], expected), tolerance) << character_.skeleton.joints[j].name;
    EXPECT_LT(glm::distance(from_offsets[j], expected), tolerance) << character_.skeleton.joints[j].name;
  }
}

TEST_P(SampleCharacter, HasOneVertexPerFileVertexAndTheFilesTriangles) {
  std::size_t vertices = 0, indices = 0;
  for (const tinygltf::Primitive& primitive : model_.meshes.at(0).primitives) {
    const std::size_t count = model_.accessors.at(static_cast<std::size_t>(primitive.attributes.at("POSITION"))).count;
    vertices += count;
    indices += primitive.indices >= 0 ? model_.accessors.at(static_cast<std::size_t>(primitive.indices)).count : count;
  }
  EXPECT_EQ(character_.vertices.size(), vertices);
  EXPECT_EQ(character_.indices.size(), indices);
  for (const std::uint32_t index : character_.indices) ASSERT_LT(index, character_.vertices.size());
}

TEST_P(SampleCharacter, VerticesHaveNormalisedWeightsOnSkeletonJoints) {
  for (const SkinnedVertex& vertex : character_.vertices) {
    EXPECT_NEAR(vertex.weights.x + vertex.weights.y + vertex.weights.z + vertex.weights.w, 1.0f, 1e-5f);
    for (int c = 0; c < 4; ++c) {
      ASSERT_LT(vertex.joints[static_cast<std::size_t>(c)], character_.skeleton.joints.size());
      EXPECT_GE(vertex.weights[c], 0.0f);
    }
    EXPECT_NEAR(glm::length(vertex.normal), 1.0f, 1e-4f);
  }
}

TEST_P(SampleCharacter, StandsUprightOnTheGroundAtItsHeight) {
  glm::vec3 low(1e30f), high(-1e30f);
  for (const SkinnedVertex& vertex : character_.vertices) {
    low = glm::min(low, vertex.position);
    high = glm::max(high, vertex.position);
  }
  const glm::vec3 size = high - low;
  EXPECT_GE(size.y, GetParam().min_height);
  EXPECT_LE(size.y, GetParam().max_height);
  // The skeleton sits inside its mesh.
  for (const glm::vec3& p : character_.rest_positions) {
    EXPECT_GE(p.y, low.y - 0.01f * size.y);
    EXPECT_LE(p.y, high.y + 0.01f * size.y);
  }
}

// Linear blend skinning as the lead's shader does it (gltf_character.h): with every joint turned
// by one rotation R about the origin, p_j = R rest_j and R_j = R, each vertex must turn with R,
// whichever joints it names, exactly when its weights sum to 1 and rest_j is its joints' rest.
TEST_P(SampleCharacter, SkinningWithOneRotationTurnsTheRestMesh) {
  const glm::mat3 turn = glm::mat3_cast(glm::angleAxis(0.7f, glm::normalize(glm::vec3(0.3f, 1.0f, -0.2f))));
  float worst = 0.0f, identity_worst = 0.0f;
  for (const SkinnedVertex& vertex : character_.vertices) {
    glm::vec3 turned(0.0f), same(0.0f);
    for (std::size_t c = 0; c < 4; ++c) {
      const glm::vec3 rest = character_.rest_positions[vertex.joints[c]];
      turned += vertex.weights[static_cast<glm::length_t>(c)] * (turn * rest + turn * (vertex.position - rest));
      same += vertex.weights[static_cast<glm::length_t>(c)] * (rest + (vertex.position - rest));
    }
    worst = std::max(worst, glm::distance(turned, turn * vertex.position));
    identity_worst = std::max(identity_worst, glm::distance(same, vertex.position));
  }
  EXPECT_LT(worst, 1e-5f * GetParam().max_height);
  EXPECT_LT(identity_worst, 1e-5f * GetParam().max_height);
}

TEST_P(SampleCharacter, DecodesTheBaseColourTexture) {
  const TextureRgba8& texture = character_.base_color_texture;
  EXPECT_EQ(texture.width, GetParam().texture_width);
  EXPECT_EQ(texture.height, GetParam().texture_height);
  ASSERT_EQ(texture.pixels.size(), static_cast<std::size_t>(texture.width) * static_cast<std::size_t>(texture.height) * 4);
  if (texture.pixels.empty()) return;
  // A real picture: not one flat colour, and opaque (neither model's texture has alpha).
  const auto [low, high] = std::minmax_element(texture.pixels.begin(), texture.pixels.end());
  EXPECT_LT(*low + 64, *high);
  for (std::size_t p = 3; p < texture.pixels.size(); p += 4) ASSERT_EQ(texture.pixels[p], 255);
}

INSTANTIATE_TEST_SUITE_P(Characters, SampleCharacter, ::testing::ValuesIn(kSamples),
                         [](const ::testing::TestParamInfo<Sample>& param_info) {
                           std::string name = param_info.param.file;
                           return name.substr(0, name.find('.'));
                         });

// Which way each model faces and where its limbs are, in the character frame the loader keeps
// (the file's): the chains the scenes use.
GltfCharacter load_sample(const char* file, float units) { return load_gltf_character(kCharacters / file, units); }

glm::vec3 rest_of(const GltfCharacter& character, const char* joint) {
  const int index = character.skeleton.find(joint);
  EXPECT_GE(index, 0) << joint;
  return index < 0 ? glm::vec3(0.0f) : character.rest_positions[static_cast<std::size_t>(index)];
}

TEST(SampleCharacterFrames, RiggedFigureFacesZWithItsRightArmTowardMinusX) {
  if (!fs::exists(kCharacters / "RiggedFigure.glb")) GTEST_SKIP() << "shared data absent: " << kCharacters;
  const GltfCharacter figure = load_sample("RiggedFigure.glb", 1.0f);
  EXPECT_GT(rest_of(figure, "node6").z, rest_of(figure, "node5").z);  // toes ahead of the ankle
  EXPECT_LT(rest_of(figure, "node15").x, -0.4f);                     // right wrist
  EXPECT_GT(rest_of(figure, "node18").x, 0.4f);                      // left wrist
}

// CesiumMan's file turns him to face +X (his root joint's rotation); the loader keeps that.
TEST(SampleCharacterFrames, CesiumManFacesXWithItsRightArmTowardPlusZ) {
  if (!fs::exists(kCharacters / "CesiumMan.glb")) GTEST_SKIP() << "shared data absent: " << kCharacters;
  const GltfCharacter man = load_sample("CesiumMan.glb", 1.0f);
  EXPECT_GT(rest_of(man, "node6").x, rest_of(man, "node5").x);
  EXPECT_GT(rest_of(man, "node15").z, 0.4f);
  EXPECT_LT(rest_of(man, "node18").z, -0.4f);
}

TEST(SampleCharacterFrames, FoxFacesZWithItsTailBehind) {
  if (!fs::exists(kCharacters / "Fox.glb")) GTEST_SKIP() << "shared data absent: " << kCharacters;
  const GltfCharacter fox = load_sample("Fox.glb", 0.01f);
  EXPECT_GT(rest_of(fox, "b_Head_05").z, rest_of(fox, "b_Hip_01").z + 0.5f);
  EXPECT_LT(rest_of(fox, "b_Tail03_014").z, rest_of(fox, "b_Hip_01").z - 0.3f);
  EXPECT_LT(rest_of(fox, "b_RightHand_08").x, 0.0f);
  EXPECT_NEAR(rest_of(fox, "b_RightHand_08").y, 0.067f, 0.01f);  // the front paw, near the ground
}

}  // namespace
}  // namespace crowd::assets
