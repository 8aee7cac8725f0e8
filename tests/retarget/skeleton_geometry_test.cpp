// The renderers' skeleton geometry: which joints the coarse level keeps, the distant level's
// capsule, and the culling sphere that must hold every pose.
#include "retarget/scene/skeleton_geometry.h"

#include <cmath>

#include <gtest/gtest.h>

#include "retarget/scene/crowd.h"
#include "retarget/scene/scene.h"

namespace crowd::retarget {
namespace {

// Root, two collinear bones up, then one bent a right angle: the joint between the collinear
// bones is merged; the bend, the leaf and the root are kept.
Skeleton bent_line() {
  Skeleton s;
  s.name = "bent";
  s.joints = {{"root", -1, {0.0f, 1.0f, 0.0f}, 0.05f},
              {"a", 0, {0.0f, 0.5f, 0.0f}, 0.05f},
              {"b", 1, {0.0f, 0.5f, 0.0f}, 0.05f},
              {"c", 2, {0.5f, 0.0f, 0.0f}, 0.08f}};
  return s;
}

TEST(SkeletonGeometry, CoarseLevelMergesCollinearBonesOnly) {
  const std::vector<bool> kept = coarse_level_joints(bent_line(), {});
  EXPECT_EQ(kept, (std::vector<bool>{true, false, true, true}));
}

TEST(SkeletonGeometry, CoarseLevelKeepsEveryJointOfADrivenChain) {
  Skeleton s = bent_line();
  s.chains.push_back({"line", {0, 1, 2, 3}});
  const DriveSpec drive{0, false};
  const std::vector<bool> kept = coarse_level_joints(s, std::span(&drive, 1));
  EXPECT_EQ(kept, (std::vector<bool>{true, true, true, true}));
}

TEST(SkeletonGeometry, SilhouetteSpansTheRestPoseAndItsWidestBone) {
  const Skeleton s = bent_line();
  const Silhouette silhouette = rest_silhouette(s);
  float widest = 0.0f;
  for (std::size_t j = 0; j < s.joints.size(); ++j)
    widest = std::max({widest, s.joints[j].radius, s.joint_sphere_radius(static_cast<int>(j))});
  EXPECT_FLOAT_EQ(silhouette.radius, widest);
  // Lowest point: the root at 1 m, less its sphere; highest: joints b and c at 2 m, plus theirs.
  EXPECT_FLOAT_EQ(silhouette.bottom, 1.0f - std::max(s.joints[0].radius, s.joint_sphere_radius(0)));
  EXPECT_FLOAT_EQ(silhouette.top, 2.0f + std::max(s.joints[3].radius, s.joint_sphere_radius(3)));
}

TEST(SkeletonGeometry, BoundsHoldEveryRestJointOfTheDefaultCrowd) {
  const Scene scene = builtin_scene("default");
  const CrowdMotion motion(scene);
  const auto characters = generate_crowd(scene.characters, scene.seed, scene.motion);
  for (std::size_t c = 0; c < 20 && c < characters.size(); ++c) {
    const auto& character = characters[c];
    const glm::vec4 bounds = character_bounds(scene, motion, character);
    const auto& skeleton = scene.characters.kinds[static_cast<std::size_t>(character.kind)].skeleton;
    for (const glm::vec3& p : skeleton.rest_positions(character_proportions(scene.characters, character)))
      EXPECT_LE(glm::length(p - glm::vec3(bounds)), bounds.w) << "character " << c;
  }
}

}  // namespace
}  // namespace crowd::retarget
