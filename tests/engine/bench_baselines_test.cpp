// The benchmark's bare reference programs do the work they are timed for: the rest-pose kernel
// gives the CPU's rest positions, the capsule kernel one capsule per bone between them, and both
// reference renderers draw the crowd (pixels differ from the background), validation-clean.
#include "engine/bench_baselines.h"

#include <cmath>

#include <gtest/gtest.h>

#include "retarget/scene/crowd.h"
#include "tests/engine/gpu_test_support.h"

namespace crowd::engine {
namespace {

glm::vec3 world(const retarget::Character& c, glm::vec3 p) {
  const float cy = std::cos(c.yaw), sy = std::sin(c.yaw);
  return c.position + glm::vec3(cy * p.x + sy * p.z, p.y, -sy * p.x + cy * p.z);
}

TEST(BenchBaselines, KernelsComputeTheRestPoseAndItsCapsules) {
  auto log = std::make_shared<ValidationLog>();
  {
    auto context = test::validated_context(log);
    const retarget::Scene scene = test::default_scene_with(70);  // not a multiple of the group size
    const auto characters = retarget::generate_crowd(scene.characters, scene.seed, scene.motion);
    BenchBaselines baselines(*context, scene, characters, 140, {160, 90});
    BaselineTimes times;
    baselines.measure_kernels(times, 2);
    EXPECT_GT(times.rest_pose_ms, 0.0);
    EXPECT_GT(times.two_bone_ms, 0.0);
    EXPECT_GT(times.capsule_write_ms, 0.0);

    const auto& skeleton = scene.characters.kinds.front().skeleton;
    const auto rest = skeleton.rest_positions();  // scale 1: the kernel's bone scales are all 1
    ASSERT_EQ(baselines.kernel_joints(), skeleton.joints.size());
    const auto joints = baselines.read_kernel_joints();
    ASSERT_EQ(joints.size(), characters.size() * rest.size());
    for (std::size_t c = 0; c < characters.size(); ++c)
      for (std::size_t j = 0; j < rest.size(); ++j) {
        const glm::vec3 expected = world(characters[c], rest[j]);
        const glm::vec4 got = joints[c * rest.size() + j];
        ASSERT_NEAR(got.x, expected.x, 1e-4) << "character " << c << " joint " << j;
        ASSERT_NEAR(got.y, expected.y, 1e-4) << "character " << c << " joint " << j;
        ASSERT_NEAR(got.z, expected.z, 1e-4) << "character " << c << " joint " << j;
      }
    const auto capsules = baselines.read_kernel_capsules();
    ASSERT_EQ(capsules.size(), characters.size() * (rest.size() - 1));
    for (const std::size_t c : {std::size_t{0}, characters.size() - 1})  // the first and last characters
      for (std::size_t bone = 0; bone + 1 < rest.size(); ++bone) {
        const auto& capsule = capsules[c * (rest.size() - 1) + bone];
        const glm::vec4 parent = joints[c * rest.size() + static_cast<std::size_t>(skeleton.joints[bone + 1].parent)];
        const glm::vec4 child = joints[c * rest.size() + bone + 1];
        ASSERT_EQ(glm::vec3(capsule.a), glm::vec3(parent)) << "character " << c << " bone " << bone;
        ASSERT_EQ(glm::vec3(capsule.b), glm::vec3(child)) << "character " << c << " bone " << bone;
      }

    baselines.measure_draws(times, 2);
    EXPECT_GT(times.impostor_draw_ms, 0.0);
    EXPECT_GT(times.mesh_draw_ms, 0.0);

    // The last draw measured, the naive mesh, covered part of the image with characters.
    const auto pixels = baselines.target().pixels();
    std::size_t covered = 0;
    for (std::size_t i = 0; i < pixels.size(); i += 4)
      if (pixels[i] != pixels[0] || pixels[i + 1] != pixels[1] || pixels[i + 2] != pixels[2]) ++covered;
    EXPECT_GT(covered, pixels.size() / 4 / 200) << "the mesh baseline drew (almost) nothing";
  }
  test::expect_validation_clean(*log);
}

}  // namespace
}  // namespace crowd::engine
