// The crowd frame's numbers, held to the CPU: with the motion off, joint positions from the
// compute pass equal the rest pose placed, turned and scaled by the CPU reference; culling counts
// what the camera sees. (With the motion on: crowd_parity_test.cpp.)
#include <cmath>
#include <memory>

#include <gtest/gtest.h>

#include "engine/camera.h"
#include "engine/crowd_renderer.h"
#include "retarget/scene/skeleton_geometry.h"
#include "retarget/scene/crowd.h"
#include "retarget/method/crowd_motion.h"
#include "retarget/scene/input_error.h"
#include "tests/engine/gpu_test_support.h"

namespace {

using crowd::retarget::Character;

glm::vec3 rotate_y(glm::vec3 v, float yaw) {
  const float c = std::cos(yaw), s = std::sin(yaw);
  return {c * v.x + s * v.z, v.y, -s * v.x + c * v.z};
}

class CrowdRendererUpload : public ::testing::TestWithParam<bool> {};

// Both upload paths: mapped device memory (lavapipe, integrated GPUs) and the staging copies of
// discrete GPUs, forced here so that synchronization validation checks them on lavapipe too.
TEST_P(CrowdRendererUpload, JointPositionsMatchCpuForwardKinematics) {
  auto log = std::make_shared<crowd::engine::ValidationLog>();
  {
    auto context = crowd::test::validated_context(log, /*force_staging=*/GetParam());
    auto scene = crowd::test::default_scene_with(100);
    scene.characters.facing_jitter = 3.0f;  // exercise arbitrary headings
    scene.motion.enabled = false;
    const auto characters = crowd::retarget::generate_crowd(scene.characters, scene.seed);
    crowd::engine::CrowdRenderer renderer(*context, scene, characters, {64, 64});
    renderer.render_frame(0);
    const auto gpu = renderer.read_joint_positions();
    const auto& skeleton = scene.characters.kinds.at(0).skeleton;
    const std::size_t joints = skeleton.joints.size();
    ASSERT_EQ(gpu.size(), characters.size() * joints);
    for (std::size_t c = 0; c < characters.size(); ++c) {
      const Character& ch = characters[c];
      // The default scene scales arms apart from the body (limb factors).
      const auto rest = skeleton.rest_positions(crowd::retarget::character_proportions(scene.characters, ch));
      for (std::size_t j = 0; j < joints; ++j) {
        const glm::vec3 expected = ch.position + rotate_y(rest[j], ch.yaw);
        const glm::vec3 actual = gpu[c * joints + j];
        EXPECT_NEAR(glm::length(actual - expected), 0.0f, 1e-5f) << "character " << c << " joint " << j;
      }
    }
  }
  crowd::test::expect_validation_clean(*log);
}

INSTANTIATE_TEST_SUITE_P(MappedAndStaged, CrowdRendererUpload, ::testing::Values(false, true),
                         [](const ::testing::TestParamInfo<bool>& param) { return param.param ? "staged" : "mapped"; });

TEST(CrowdRenderer, CullingCountsOnlyCharactersInView) {
  auto log = std::make_shared<crowd::engine::ValidationLog>();
  {
    auto context = crowd::test::validated_context(log);
    auto scene = crowd::test::default_scene_with(200);
    const auto characters = crowd::retarget::generate_crowd(scene.characters, scene.seed);
    const crowd::retarget::CrowdMotion motion(scene);
    // The whole crowd, then a narrow view of part of it: the GPU count equals the CPU frustum test.
    for (const float fov : {scene.camera.fov_y, 0.12f}) {
      scene.camera.fov_y = fov;
      crowd::engine::CrowdRenderer renderer(*context, scene, characters, {128, 72});
      const auto frame = renderer.render_frame(0);
      const auto camera = crowd::engine::camera_matrices(scene.camera, 128.0f / 72.0f);
      std::uint32_t expected = 0;
      for (const Character& ch : characters) {
        const glm::vec4 bounds = crowd::retarget::character_bounds(scene, motion, ch);
        if (crowd::engine::sphere_in_frustum(camera.frustum, ch.position + rotate_y(glm::vec3(bounds), ch.yaw),
                                             bounds.w))
          ++expected;
      }
      EXPECT_GT(expected, 0u);
      if (fov < 0.2f) {
        EXPECT_LT(expected, characters.size()) << "the narrow view should cull some characters";
      }
      EXPECT_EQ(frame.visible_characters, expected);
      // Full detail draws every bone, coarse its LOD bones, distant one capsule.
      const std::uint32_t full = frame.visible_characters - frame.coarse_characters - frame.distant_characters;
      const std::uint32_t coarse_bones = renderer.data().kinds[0].joints.w;
      EXPECT_EQ(frame.capsules_drawn, full * renderer.max_capsules_per_character() +
                                          frame.coarse_characters * coarse_bones + frame.distant_characters);
    }
    scene.camera.target = scene.camera.position + glm::vec3(0.0f, 10.0f, 0.01f);  // looking at the sky
    crowd::engine::CrowdRenderer renderer(*context, scene, characters, {128, 72});
    const auto frame = renderer.render_frame(0);
    EXPECT_EQ(frame.visible_characters, 0u);
    EXPECT_EQ(frame.capsules_drawn, 0u);
  }
  crowd::test::expect_validation_clean(*log);
}

TEST(CrowdRenderer, LevelsOfDetailFollowTheirThresholds) {
  auto log = std::make_shared<crowd::engine::ValidationLog>();
  {
    auto context = crowd::test::validated_context(log);
    auto scene = crowd::test::default_scene_with(100);
    const auto characters = crowd::retarget::generate_crowd(scene.characters, scene.seed, scene.motion);
    struct Case {
      float coarse, distant;
    };
    for (const Case levels : {Case{0.0f, 0.0f}, Case{1e4f, 0.0f}, Case{1e4f, 1e4f}}) {
      scene.render.lod_pixels = levels.coarse;
      scene.render.lod_distant_pixels = levels.distant;
      crowd::engine::CrowdRenderer renderer(*context, scene, characters, {128, 72});
      const auto frame = renderer.render_frame(3);
      ASSERT_GT(frame.visible_characters, 0u);
      const std::uint32_t coarse_bones = renderer.data().kinds[0].joints.w;
      EXPECT_LT(coarse_bones, renderer.max_capsules_per_character());
      if (levels.distant > 0.0f) {  // everyone is one capsule
        EXPECT_EQ(frame.distant_characters, frame.visible_characters);
        EXPECT_EQ(frame.capsules_drawn, frame.visible_characters);
      } else if (levels.coarse > 0.0f) {  // everyone coarse
        EXPECT_EQ(frame.coarse_characters, frame.visible_characters);
        EXPECT_EQ(frame.capsules_drawn, frame.visible_characters * coarse_bones);
      } else {  // everyone in full detail
        EXPECT_EQ(frame.coarse_characters + frame.distant_characters, 0u);
        EXPECT_EQ(frame.capsules_drawn, frame.visible_characters * renderer.max_capsules_per_character());
      }
    }
  }
  crowd::test::expect_validation_clean(*log);
}

TEST(CrowdRenderer, CrowdTooLargeForTheDeviceIsBadInput) {
  auto log = std::make_shared<crowd::engine::ValidationLog>();
  {
    auto context = crowd::test::validated_context(log);
    const auto scene = crowd::test::default_scene_with(1);
    // 2 million characters of 20 bones need 1.2 GiB of bone instances: past lavapipe's 128 MiB
    // storage-buffer range. Only the count matters to the check, so the characters stay default.
    const std::vector<Character> characters(2'000'000);
    EXPECT_THROW(crowd::engine::CrowdRenderer(*context, scene, characters, {64, 64}), crowd::retarget::InputError);
  }
  crowd::test::expect_validation_clean(*log);
}

}  // namespace
