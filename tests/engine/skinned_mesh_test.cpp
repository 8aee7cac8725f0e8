// A skinned glTF character on the GPU lands where its mesh is: at rest, the pixels it covers span
// what its rest mesh projects to (placement, the heading fix, scale); in motion, its hand's skin
// is drawn where the compute pass put the hand's joint. Far characters of the same kind are
// capsules (the level of detail). Skips without the data folder that holds the characters.
#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <string>

#include <gtest/gtest.h>

#include "assets/kind_assets.h"
#include "engine/camera.h"
#include "engine/crowd_renderer.h"
#include "retarget/scene/crowd.h"
#include "retarget/scene/scene.h"
#include "tests/engine/gpu_test_support.h"
#include "tests/engine/shared_data.h"

namespace {

constexpr int kWidth = 320, kHeight = 240;

std::string one_cesium_man(const std::string& position, const std::string& motion) {
  return R"({"seed": 3, "characters": {"kinds": [{"skeleton": "gltf:characters/CesiumMan.glb", "facing_deg": 90,
      "chains": [{"name": "right_arm", "joints": ["node13", "node14", "node15"], "pole": [0, 0, -1]}],
      "chain": "right_arm"}],
    "list": [{"position": )" + position + R"(, "facing_deg": 20, "scale": 1.1}]},)" + motion + R"(
    "camera": {"position": [0.4, 1.1, 3.2], "target": [0, 0.85, 0], "fov_deg": 45},
    "render": {"width": 320, "height": 240, "fps": 30}})";
}

struct Box {
  float left = std::numeric_limits<float>::infinity(), right = -std::numeric_limits<float>::infinity();
  float top = std::numeric_limits<float>::infinity(), bottom = -std::numeric_limits<float>::infinity();
  void add(float x, float y) {
    left = std::min(left, x);
    right = std::max(right, x);
    top = std::min(top, y);
    bottom = std::max(bottom, y);
  }
};

struct Rendered {
  std::vector<std::uint8_t> pixels;
  crowd::engine::FrameResult result;
  std::vector<glm::vec3> joints;
};

Rendered render(const crowd::retarget::Scene& scene, int frame) {
  auto log = std::make_shared<crowd::engine::ValidationLog>();
  Rendered out;
  {
    auto context = crowd::test::validated_context(log);
    const auto characters = crowd::retarget::generate_crowd(scene.characters, scene.seed, scene.motion);
    crowd::engine::CrowdRenderer renderer(*context, scene, characters, {kWidth, kHeight});
    out.result = renderer.render_frame(frame);
    const auto pixels = renderer.target().pixels();
    out.pixels.assign(pixels.begin(), pixels.end());
    out.joints = renderer.read_joint_positions();
  }
  crowd::test::expect_validation_clean(*log);
  return out;
}

// Pixels where the character is: where the frame differs from the same scene without it.
std::vector<bool> covered(const Rendered& with, const Rendered& without) {
  std::vector<bool> mask(kWidth * kHeight);
  for (std::size_t i = 0; i < mask.size(); ++i)
    for (int c = 0; c < 3; ++c)
      if (std::abs(int(with.pixels[i * 4 + c]) - int(without.pixels[i * 4 + c])) > 6) mask[i] = true;
  return mask;
}

glm::vec2 to_pixel(const crowd::retarget::Scene& scene, glm::vec3 world) {
  const auto camera = crowd::engine::camera_matrices(scene.camera, float(kWidth) / float(kHeight));
  const glm::vec4 clip = camera.view_projection * glm::vec4(world, 1.0f);
  return {(clip.x / clip.w * 0.5f + 0.5f) * static_cast<float>(kWidth), (clip.y / clip.w * 0.5f + 0.5f) * static_cast<float>(kHeight)};
}

class SkinnedMesh : public ::testing::Test {
 protected:
  void SetUp() override {
    if (!crowd::test::shared_data_present()) GTEST_SKIP() << "no data folder with the glTF characters (../shared/data or CROWD_DATA_DIR)";
  }
};

TEST_F(SkinnedMesh, AtRestCoversWhatItsRestMeshProjectsTo) {
  const auto scene = crowd::retarget::parse_scene(one_cesium_man("[0, 0, 0]", ""), "builtin:skinned.json");
  const auto away = crowd::retarget::parse_scene(one_cesium_man("[500, 0, 0]", ""), "builtin:skinned.json");
  const Rendered with = render(scene, 0), without = render(away, 0);
  EXPECT_EQ(with.result.skinned_characters, 1u);
  EXPECT_EQ(with.result.capsules_drawn, 0u) << "a near skinned character draws no capsules";
  EXPECT_GE(with.result.triangles, 4672u) << "CesiumMan's 4672 triangles";
  const auto mask = covered(with, without);
  Box drawn;
  for (int y = 0; y < kHeight; ++y)
    for (int x = 0; x < kWidth; ++x)
      if (mask[y * kWidth + x]) drawn.add(static_cast<float>(x) + 0.5f, static_cast<float>(y) + 0.5f);

  // Where the rest mesh is, by the CPU: the kind's vertices turned by the character's heading,
  // scaled and placed.
  const auto* asset = dynamic_cast<const crowd::assets::GltfKindAsset*>(scene.characters.kinds[0].asset.get());
  ASSERT_NE(asset, nullptr);
  const auto characters = crowd::retarget::generate_crowd(scene.characters, scene.seed, scene.motion);
  Box expected;
  for (const auto& v : asset->character.vertices) {
    const glm::vec3 world = crowd::retarget::character_to_world(characters[0], v.position * 1.1f);
    const glm::vec2 p = to_pixel(scene, world);
    expected.add(p.x, p.y);
  }
  // The contact shadow lies around the feet, so the bottom edge is not compared.
  EXPECT_NEAR(drawn.top, expected.top, 2.0f);
  EXPECT_NEAR(drawn.left, expected.left, 2.0f);
  EXPECT_NEAR(drawn.right, expected.right, 2.0f);
  EXPECT_GT(drawn.bottom, expected.bottom - 2.0f) << "the feet are drawn down to the ground";
}

TEST_F(SkinnedMesh, TheHandsSkinFollowsTheSolvedHand) {
  const std::string motion = R"( "motion": {"curve": "curves/cmu_wave.json"},)";
  const auto scene = crowd::retarget::parse_scene(one_cesium_man("[0, 0, 0]", motion), "builtin:skinned.json");
  const auto away = crowd::retarget::parse_scene(one_cesium_man("[500, 0, 0]", motion), "builtin:skinned.json");
  for (const int frame : {0, 9}) {
    const Rendered with = render(scene, frame), without = render(away, frame);
    const auto mask = covered(with, without);
    // The wrist joint (node15, the chain's effector) projected: the skin around it is drawn.
    const auto& skeleton = scene.characters.kinds[0].skeleton;
    const int wrist = skeleton.find("node15");
    ASSERT_GE(wrist, 0);
    const glm::vec2 p = to_pixel(scene, with.joints[static_cast<std::size_t>(wrist)]);
    int near = 0;
    for (int dy = -2; dy <= 2; ++dy)
      for (int dx = -2; dx <= 2; ++dx) {
        const int x = int(p.x) + dx, y = int(p.y) + dy;
        if (x >= 0 && y >= 0 && x < kWidth && y < kHeight && mask[y * kWidth + x]) ++near;
      }
    EXPECT_GT(near, 12) << "frame " << frame << ": the wrist is at pixel " << p.x << "," << p.y << " but little skin is drawn there";
  }
}

TEST_F(SkinnedMesh, FarCharactersOfAMeshKindAreCapsules) {
  auto scene = crowd::retarget::parse_scene(one_cesium_man("[0, 0, -60]", ""), "builtin:skinned.json");
  const Rendered far = render(scene, 0);
  EXPECT_EQ(far.result.visible_characters, 1u);
  EXPECT_EQ(far.result.skinned_characters, 0u);
  EXPECT_GT(far.result.capsules_drawn, 0u);
}

}  // namespace
