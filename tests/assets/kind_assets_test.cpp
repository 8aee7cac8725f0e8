#include "assets/kind_assets.h"

#include <filesystem>

#include <glm/geometric.hpp>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "retarget/scene/input_error.h"
#include "retarget/scene/scene.h"

namespace crowd::assets {
namespace {

using ::testing::HasSubstr;
namespace fs = std::filesystem;

const fs::path kData(CROWD_SHARED_DATA_DIR);

class KindAssets : public ::testing::Test {
 protected:
  void SetUp() override { register_kind_assets(); }
};

std::string scene_in_data(const std::string& kinds) {
  return R"({"characters": {"count": 2, "kinds": [)" + kinds + R"(]}})";
}

TEST_F(KindAssets, AGltfCharacterIsAKindWithTheChainsTheSceneGives) {
  if (!fs::exists(kData / "characters/CesiumMan.glb")) GTEST_SKIP() << "shared data absent: " << kData;
  const auto scene = retarget::parse_scene(scene_in_data(R"({"skeleton": "gltf:characters/CesiumMan.glb", "name": "cesium",
      "chains": [{"name": "right_arm", "joints": ["node13", "node14", "node15"]}], "chain": "right_arm"})"),
                                           kData / "scene.json");
  const auto& kind = scene.characters.kinds.at(0);
  EXPECT_EQ(kind.name, "cesium");
  ASSERT_TRUE(kind.asset);
  EXPECT_EQ(kind.asset->scheme, "gltf");
  const auto* gltf = dynamic_cast<const GltfKindAsset*>(kind.asset.get());
  ASSERT_NE(gltf, nullptr);
  EXPECT_FALSE(gltf->character.vertices.empty());
  EXPECT_EQ(kind.skeleton.joints.size(), gltf->character.skeleton.joints.size());
  ASSERT_EQ(kind.skeleton.chains.size(), 1u);
  EXPECT_EQ(kind.chain, "right_arm");
  // Shoulder, elbow and wrist: nodes 13, 14 and 15, on his right (+Z: the file has him face +X).
  const auto& chain = kind.skeleton.chains[0];
  ASSERT_EQ(chain.joints.size(), 3u);
  for (std::size_t i = 0; i < 3; ++i) {
    EXPECT_EQ(gltf->character.joint_nodes[static_cast<std::size_t>(chain.joints[i])], 13 + static_cast<int>(i));
    EXPECT_GT(gltf->character.rest_positions[static_cast<std::size_t>(chain.joints[i])].z, 0.05f);
  }
}

TEST_F(KindAssets, FacingTurnsAModelThatFacesAnotherWayToFacePlusZ) {
  if (!fs::exists(kData / "characters/CesiumMan.glb")) GTEST_SKIP() << "shared data absent: " << kData;
  const auto kind_with = [&](const std::string& facing) {
    return retarget::parse_scene(scene_in_data(R"({"skeleton": "gltf:characters/CesiumMan.glb")" + facing + "}"),
                                 kData / "scene.json")
        .characters.kinds.at(0);
  };
  const auto as_filed = kind_with(""), turned = kind_with(R"(, "facing_deg": 90)");
  const auto* file = dynamic_cast<const GltfKindAsset*>(as_filed.asset.get());
  const auto* gltf = dynamic_cast<const GltfKindAsset*>(turned.asset.get());
  ASSERT_TRUE(file && gltf);
  EXPECT_FLOAT_EQ(turned.asset->facing_deg, 90.0f);
  // He faces +X in the file; turned by -90° about +Y, +X goes to +Z and his right side (+Z) to -X.
  const std::vector<glm::vec3> rest = turned.skeleton.rest_positions(), rest_file = as_filed.skeleton.rest_positions();
  for (std::size_t j = 0; j < rest.size(); ++j) {
    EXPECT_NEAR(rest[j].x, -rest_file[j].z, 1e-5f) << "joint " << j;
    EXPECT_NEAR(rest[j].y, rest_file[j].y, 1e-5f) << "joint " << j;
    EXPECT_NEAR(rest[j].z, rest_file[j].x, 1e-5f) << "joint " << j;
    EXPECT_NEAR(glm::distance(gltf->character.rest_positions[j], rest[j]), 0.0f, 1e-5f) << "joint " << j;
  }
  for (std::size_t v = 0; v < gltf->character.vertices.size(); v += 97) {
    const glm::vec3 p = gltf->character.vertices[v].position, q = file->character.vertices[v].position;
    EXPECT_NEAR(p.x, -q.z, 1e-5f);
    EXPECT_NEAR(p.z, q.x, 1e-5f);
    const glm::vec3 n = gltf->character.vertices[v].normal, m = file->character.vertices[v].normal;
    EXPECT_NEAR(n.x, -m.z, 1e-5f);
    EXPECT_NEAR(n.z, m.x, 1e-5f);
  }
  EXPECT_THROW((void)kind_with(R"(, "facing_deg": 400)"), retarget::InputError);
}

TEST_F(KindAssets, AGltfKindsUnitsScaleItsSkeletonAndMesh) {
  if (!fs::exists(kData / "characters/Fox.glb")) GTEST_SKIP() << "shared data absent: " << kData;
  const auto scene = retarget::parse_scene(scene_in_data(R"({"skeleton": "gltf:characters/Fox.glb", "units": 0.01,
      "chains": [{"name": "tail", "joints": ["b_Tail01_012", "b_Tail02_013", "b_Tail03_014"]}]})"),
                                           kData / "scene.json");
  const auto& kind = scene.characters.kinds.at(0);
  EXPECT_EQ(kind.chain, "tail");
  EXPECT_FLOAT_EQ(kind.asset->units, 0.01f);
  // The Fox's head, 60.7 file units up, is 0.607 m up.
  const std::vector<glm::vec3> rest = kind.skeleton.rest_positions();
  EXPECT_NEAR(rest.at(static_cast<std::size_t>(kind.skeleton.find("b_Head_05"))).y, 0.607f, 0.001f);
  const auto* gltf = dynamic_cast<const GltfKindAsset*>(kind.asset.get());
  ASSERT_NE(gltf, nullptr);
  float top = 0.0f;
  for (const auto& vertex : gltf->character.vertices) top = std::max(top, vertex.position.y);
  EXPECT_NEAR(top, 0.789f, 0.001f);
}

TEST_F(KindAssets, ABvhHierarchyIsAKindInMetres) {
  const fs::path wave = kData / "mocap/cmu_13_26_direct_traffic_wave.bvh";
  if (!fs::exists(wave)) GTEST_SKIP() << "shared data absent: " << wave;
  const auto scene = retarget::parse_scene(scene_in_data(R"({"skeleton": "bvh:mocap/cmu_13_26_direct_traffic_wave.bvh",
      "chains": [{"name": "right_arm", "joints": ["RightArm", "RightForeArm", "RightHand"]}]})"),
                                           kData / "scene.json");
  const auto& kind = scene.characters.kinds.at(0);
  EXPECT_EQ(kind.chain, "right_arm");  // the first chain, as for any skeleton
  const auto* bvh = dynamic_cast<const BvhKindAsset*>(kind.asset.get());
  ASSERT_NE(bvh, nullptr);
  EXPECT_NEAR(bvh->units, 0.056444f, 1e-6f);  // CMU's units
  // Standing about 1.7 m tall at the T-pose's offsets.
  float top = 0.0f;
  for (const auto& p : kind.skeleton.rest_positions()) top = std::max(top, p.y);
  EXPECT_GT(top, 1.4f);
  EXPECT_LT(top, 2.0f);
}

TEST_F(KindAssets, ErrorsNameTheFieldAndTheFile) {
  const auto error = [](const std::string& kinds) {
    try {
      (void)retarget::parse_scene(scene_in_data(kinds), kData / "scene.json");
    } catch (const retarget::InputError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_THAT(error(R"({"skeleton": "gltf:characters/Nobody.glb"})"),
              HasSubstr("characters.kinds[0].skeleton: no such file: "));
  EXPECT_THAT(error(R"({"skeleton": "humanoid", "units": 0.01})"),
              HasSubstr("characters.kinds[0].units: applies only to a \"gltf:\" or \"bvh:\" skeleton"));
  if (!fs::exists(kData / "characters/CesiumMan.glb")) return;
  EXPECT_THAT(error(R"({"skeleton": "gltf:characters/CesiumMan.glb", "chains": [{"name": "a", "joints": ["node13", "nobody"]}]})"),
              HasSubstr("unknown joint \"nobody\""));
}

}  // namespace
}  // namespace crowd::assets
