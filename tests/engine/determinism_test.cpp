// Same scene and seed, same output: two independent renders (fresh renderer, fresh crowd) of a
// moving scene give byte-identical images, joint positions and drive results, frame after frame.
#include <cstring>
#include <filesystem>
#include <memory>
#include <vector>

#include <gtest/gtest.h>

#include "engine/crowd_renderer.h"
#include "retarget/scene/crowd.h"
#include "retarget/scene/scene.h"
#include "tests/engine/gpu_test_support.h"

namespace {

struct Capture {
  std::vector<std::uint8_t> pixels;
  std::vector<glm::vec3> joints;
  std::vector<crowd::gpu::DriveResultGpu> drives;
};

std::vector<Capture> render(crowd::engine::Context& context, const crowd::retarget::Scene& scene) {
  const auto characters = crowd::retarget::generate_crowd(scene.characters, scene.seed, scene.motion);
  crowd::engine::CrowdRenderer renderer(context, scene, characters, {320, 180});
  std::vector<Capture> frames;
  for (const int frame : {0, 9, 31}) {
    renderer.render_frame(frame);
    const auto pixels = renderer.target().pixels();
    frames.push_back({{pixels.begin(), pixels.end()}, renderer.read_joint_positions(), renderer.read_drive_results()});
  }
  return frames;
}

TEST(Determinism, TwoRendersOfTheSameSceneAreIdentical) {
  const std::filesystem::path scenes = std::filesystem::path(CROWD_SOURCE_DIR) / "scenes";
  for (const char* name : {"default", "tentacles"}) {
    auto log = std::make_shared<crowd::engine::ValidationLog>();
    {
      auto context = crowd::test::validated_context(log);
      const auto scene = crowd::retarget::load_scene(scenes / (std::string(name) + ".json"));
      const auto first = render(*context, scene);
      const auto second = render(*context, scene);
      ASSERT_EQ(first.size(), second.size());
      for (std::size_t f = 0; f < first.size(); ++f) {
        EXPECT_EQ(first[f].pixels, second[f].pixels) << name << " frame " << f;
        ASSERT_EQ(first[f].joints.size(), second[f].joints.size());
        EXPECT_EQ(std::memcmp(first[f].joints.data(), second[f].joints.data(), first[f].joints.size() * sizeof(glm::vec3)), 0)
            << name << " frame " << f;
        ASSERT_EQ(first[f].drives.size(), second[f].drives.size());
        EXPECT_EQ(std::memcmp(first[f].drives.data(), second[f].drives.data(),
                              first[f].drives.size() * sizeof(crowd::gpu::DriveResultGpu)),
                  0)
            << name << " frame " << f;
      }
      // The frames differ from each other: the crowd moves.
      EXPECT_NE(first[0].joints, first[1].joints) << name;
    }
    crowd::test::expect_validation_clean(*log);
  }
}

}  // namespace
