// The compute pass counts characters whose joints, targets or errors come out NaN or infinite and
// names the first, so that `crowd render` fails a frame that has one instead of reporting it.
// Bounded inputs never produce one; here the crowd is built in memory, past the bounds.
#include <limits>
#include <memory>

#include <gtest/gtest.h>

#include "engine/crowd_renderer.h"
#include "retarget/scene/crowd.h"
#include "retarget/scene/scene.h"
#include "tests/engine/gpu_test_support.h"

namespace {

TEST(NonFiniteResults, ACleanCrowdHasNone) {
  auto log = std::make_shared<crowd::engine::ValidationLog>();
  {
    auto context = crowd::test::validated_context(log);
    const auto scene = crowd::test::default_scene_with(64);
    const auto characters = crowd::retarget::generate_crowd(scene.characters, scene.seed, scene.motion);
    crowd::engine::CrowdRenderer renderer(*context, scene, characters, {160, 90});
    for (const int frame : {0, 17}) {
      const auto result = renderer.render_frame(frame);
      EXPECT_EQ(result.non_finite_characters, 0u) << "frame " << frame;
      EXPECT_EQ(result.first_non_finite, -1) << "frame " << frame;
    }
  }
  crowd::test::expect_validation_clean(*log);
}

TEST(NonFiniteResults, CharactersPastTheFloatRangeAreCountedAndTheFirstNamed) {
  auto log = std::make_shared<crowd::engine::ValidationLog>();
  {
    auto context = crowd::test::validated_context(log);
    const auto scene = crowd::test::default_scene_with(64);
    auto characters = crowd::retarget::generate_crowd(scene.characters, scene.seed, scene.motion);
    // Placed at the largest float, every joint of these two lands at or past it (infinite), and
    // so does the drive's world target; the 62 others are as usual.
    characters[40].position.x = std::numeric_limits<float>::max();
    characters[5].position.z = -std::numeric_limits<float>::max();
    crowd::engine::CrowdRenderer renderer(*context, scene, characters, {160, 90});
    const auto result = renderer.render_frame(3);
    EXPECT_EQ(result.non_finite_characters, 2u);
    EXPECT_EQ(result.first_non_finite, 5);
  }
  crowd::test::expect_validation_clean(*log);
}

}  // namespace
