// Picking: ray-capsule hits against analytic cases, and the nearest character wins.
#include <cmath>

#include <gtest/gtest.h>

#include "engine/viewer/picking.h"
#include "retarget/method/crowd_motion.h"

namespace {

using crowd::engine::viewer::Ray;
using crowd::engine::viewer::ray_capsule_hit;

Ray ray_from(glm::vec3 origin, glm::vec3 direction) { return {origin, glm::normalize(direction)}; }

TEST(RayCapsule, AnalyticHitsAndMisses) {
  // A vertical capsule from (0,0,0) to (0,2,0), radius 0.5; rays along -Z from z = 10.
  const glm::vec3 a(0, 0, 0), b(0, 2, 0);
  const auto head_on = ray_capsule_hit(ray_from({0, 1, 10}, {0, 0, -1}), a, b, 0.5f);
  ASSERT_TRUE(head_on);
  EXPECT_NEAR(*head_on, 9.5f, 1e-5f);
  const auto grazing = ray_capsule_hit(ray_from({0.3f, 1, 10}, {0, 0, -1}), a, b, 0.5f);
  ASSERT_TRUE(grazing);
  EXPECT_NEAR(*grazing, 10.0f - 0.4f, 1e-5f);  // sqrt(0.5² − 0.3²) = 0.4
  EXPECT_FALSE(ray_capsule_hit(ray_from({0.6f, 1, 10}, {0, 0, -1}), a, b, 0.5f)) << "beside it";
  EXPECT_FALSE(ray_capsule_hit(ray_from({0, 2.6f, 10}, {0, 0, -1}), a, b, 0.5f)) << "above the cap";
  const auto cap = ray_capsule_hit(ray_from({0, 2.3f, 10}, {0, 0, -1}), a, b, 0.5f);
  ASSERT_TRUE(cap) << "through the top cap";
  EXPECT_NEAR(*cap, 10.0f - 0.4f, 1e-5f);
  EXPECT_FALSE(ray_capsule_hit(ray_from({0, 1, 10}, {0, 0, 1}), a, b, 0.5f)) << "pointing away";
  const auto along = ray_capsule_hit(ray_from({0, 10, 0}, {0, -1, 0}), a, b, 0.5f);
  ASSERT_TRUE(along) << "down the axis";
  EXPECT_NEAR(*along, 7.5f, 1e-4f);
  const auto inside = ray_capsule_hit(ray_from({0, 1, 0}, {1, 0, 0}), a, b, 0.5f);
  ASSERT_TRUE(inside);
  EXPECT_FLOAT_EQ(*inside, 0.0f);
}

TEST(PickCharacter, TheNearestCharacterOnTheRayWins) {
  crowd::retarget::Scene scene;
  crowd::retarget::KindSpec kind;
  kind.name = "arm2";
  kind.skeleton = *crowd::retarget::builtin_skeleton("arm2");
  scene.characters.kinds.push_back(kind);
  const std::size_t joints = kind.skeleton.joints.size();
  // Two characters, the second nearer the eye on +Z; joints written as if posed.
  std::vector<crowd::retarget::Character> characters(2);
  std::vector<crowd::gpu::CharacterGpu> packed(2);
  std::vector<glm::vec3> world;
  for (std::size_t c = 0; c < 2; ++c) {
    characters[c].position = {0, 0, c == 0 ? 0.0f : 3.0f};
    packed[c].first_joint = static_cast<std::uint32_t>(world.size());
    glm::vec3 p = characters[c].position + glm::vec3(0, 1.4f, 0);
    for (std::size_t j = 0; j < joints; ++j, p.x += 0.3f) world.push_back(p);
  }
  std::vector<float> scales(world.size(), 1.0f);
  using crowd::engine::viewer::pick_character;
  const Ray ray = ray_from({0.3f, 1.4f, 20}, {0, 0, -1});
  const auto picked = pick_character(ray, scene, characters, packed, scales, world);
  ASSERT_TRUE(picked);
  EXPECT_EQ(*picked, 1);
  const Ray miss = ray_from({5, 1.4f, 20}, {0, 0, -1});
  EXPECT_FALSE(pick_character(miss, scene, characters, packed, scales, world));
  // From behind (−Z side), the first character is the nearer one.
  const Ray back = ray_from({0.3f, 1.4f, -20}, {0, 0, 1});
  EXPECT_EQ(pick_character(back, scene, characters, packed, scales, world), 0);
  // Bones are as thick as drawn: 0.12 m beside the arm misses it at scale 1 and hits it at
  // three times the bone scale (arm2's radii are 0.035 to 0.05 m).
  const Ray beside = ray_from({0.3f, 1.52f, 20}, {0, 0, -1});
  EXPECT_FALSE(pick_character(beside, scene, characters, packed, scales, world));
  std::fill(scales.begin() + packed[1].first_joint, scales.end(), 3.0f);
  EXPECT_EQ(pick_character(beside, scene, characters, packed, scales, world), 1);
}

}  // namespace
