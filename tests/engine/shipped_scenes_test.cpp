// Every scene the project ships parses, renders two frames with validation and synchronization
// validation at zero messages, draws characters, and reports effector errors when it moves.
#include <algorithm>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "engine/crowd_renderer.h"
#include "retarget/scene/crowd.h"
#include "retarget/scene/scene.h"
#include "tests/engine/gpu_test_support.h"
#include "tests/engine/shared_data.h"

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
  const auto path = std::filesystem::path(CROWD_SOURCE_DIR) / "scenes" / (GetParam() + ".json");
  if (crowd::test::scene_uses_assets(path) && !crowd::test::shared_data_present())
    GTEST_SKIP() << GetParam() << " reads characters or mocap from the data folder, which is not here (../shared/data or CROWD_DATA_DIR)";
  auto log = std::make_shared<crowd::engine::ValidationLog>();
  {
    auto context = crowd::test::validated_context(log);
    const auto scene = crowd::retarget::load_scene(path);
    const auto characters = crowd::retarget::generate_crowd(scene.characters, scene.seed, scene.motion);
    crowd::engine::CrowdRenderer renderer(*context, scene, characters, {160, 90});
    for (const int frame : {scene.render.first_frame, scene.render.first_frame + 5}) {
      const auto result = renderer.render_frame(frame);
      EXPECT_GT(result.visible_characters, 0u) << GetParam() << " frame " << frame;
      if (scene.motion.enabled) {
        EXPECT_GT(result.drives, 0u);
        // Every shipped scene's characters follow their curve: no target is missed by more than
        // the solver's tolerance, and those that fit their targets to their reach never clamp.
        EXPECT_EQ(result.missed, 0u) << GetParam() << " frame " << frame;
        const bool fitted = std::all_of(scene.characters.kinds.begin(), scene.characters.kinds.end(), [](const auto& k) {
          return k.target.reach == crowd::retarget::ReachMode::Fit;
        });
        if (fitted) {
          EXPECT_EQ(result.clamped_fraction, 0.0) << GetParam() << " frame " << frame;
        }
      }
    }
  }
  crowd::test::expect_validation_clean(*log);
}

INSTANTIATE_TEST_SUITE_P(All, ShippedScene, ::testing::ValuesIn(shipped_scenes()),
                         [](const ::testing::TestParamInfo<std::string>& param) { return param.param; });

}  // namespace

namespace {

// scenes/wall_writing.json: every writer's hand on its own patch of the one wall (the same size,
// height and distance in metres for a child as for a giant), tracing the same figure there, and
// no target clamped: the GPU's poses read back, frame by frame.
TEST(WallWriting, EveryHandTracesTheSameFigureOnItsPatchOfTheWall) {
  auto log = std::make_shared<crowd::engine::ValidationLog>();
  {
    auto context = crowd::test::validated_context(log);
    const auto scene = crowd::retarget::load_scene(std::filesystem::path(CROWD_SOURCE_DIR) / "scenes/wall_writing.json");
    const auto characters = crowd::retarget::generate_crowd(scene.characters, scene.seed, scene.motion);
    const auto& kind = scene.characters.kinds.front();
    ASSERT_EQ(kind.target.kind, crowd::retarget::TargetKind::Plane);
    const auto& patch = kind.target.plane;
    const int hand = kind.skeleton.find("left_hand");
    ASSERT_GE(hand, 0);
    crowd::engine::CrowdRenderer renderer(*context, scene, characters, {160, 90});
    for (int frame = scene.render.first_frame; frame <= scene.render.last_frame; frame += 4) {
      renderer.render_frame(frame);
      const auto joints = renderer.read_joint_positions();
      const auto drives = renderer.read_drive_results();
      glm::vec2 first(0.0f);
      for (std::size_t c = 0; c < characters.size(); ++c) {
        const auto& ch = characters[c];
        ASSERT_FLOAT_EQ(ch.yaw, 0.0f);  // the wall's axes are the world's for characters facing +Z
        const glm::vec3 p = joints[renderer.data().characters[c].first_joint + static_cast<std::size_t>(hand)] -
                            (ch.position + patch.center);
        EXPECT_NEAR(p.z, 0.0f, 1e-4f) << "frame " << frame << " character " << c << ": off the wall";
        EXPECT_LE(std::abs(p.x), 0.5f * patch.size.x + 1e-4f) << frame << " " << c;
        EXPECT_LE(std::abs(p.y), 0.5f * patch.size.y + 1e-4f) << frame << " " << c;
        EXPECT_EQ(drives[renderer.data().characters[c].first_drive].clamped, 0u) << frame << " " << c;
        // The same place on the patch for every character (they share the phase).
        if (c == 0) first = glm::vec2(p);
        EXPECT_NEAR(p.x, first.x, 1e-4f) << frame << " " << c;
        EXPECT_NEAR(p.y, first.y, 1e-4f) << frame << " " << c;
      }
    }
  }
  crowd::test::expect_validation_clean(*log);
}

}  // namespace
