// Every scene the project ships parses, renders two frames with validation and synchronization
// validation at zero messages, draws characters, and reports effector errors when it moves.
#include <algorithm>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "engine/crowd_renderer.h"
#include "retarget/crowd.h"
#include "retarget/scene.h"
#include "tests/engine/gpu_test_support.h"

namespace {

std::vector<std::string> shipped_scenes() {
  std::vector<std::string> names;
  for (const auto& entry : std::filesystem::directory_iterator(std::filesystem::path(CROWD_SOURCE_DIR) / "scenes"))
    if (entry.path().extension() == ".json") names.push_back(entry.path().stem().string());
  std::sort(names.begin(), names.end());
  return names;
}

class ShippedScene : public ::testing::TestWithParam<std::string> {};

TEST_P(ShippedScene, RendersCleanlyUnderValidation) {
  auto log = std::make_shared<crowd::engine::ValidationLog>();
  {
    auto context = crowd::test::validated_context(log);
    const auto scene =
        crowd::retarget::load_scene(std::filesystem::path(CROWD_SOURCE_DIR) / "scenes" / (GetParam() + ".json"));
    const auto characters = crowd::retarget::generate_crowd(scene.characters, scene.seed, scene.motion);
    crowd::engine::CrowdRenderer renderer(*context, scene, characters, {160, 90});
    for (const int frame : {scene.render.first_frame, scene.render.first_frame + 5}) {
      const auto result = renderer.render_frame(frame);
      EXPECT_GT(result.visible_characters, 0u) << GetParam() << " frame " << frame;
      if (scene.motion.enabled) {
        EXPECT_GT(result.drives, 0u);
        EXPECT_LT(result.mean_error, 0.1) << "effectors should mostly reach their targets";
      }
    }
  }
  crowd::test::expect_validation_clean(*log);
}

INSTANTIATE_TEST_SUITE_P(All, ShippedScene, ::testing::ValuesIn(shipped_scenes()),
                         [](const ::testing::TestParamInfo<std::string>& param) { return param.param; });

}  // namespace
