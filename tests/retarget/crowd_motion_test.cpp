#include "retarget/method/crowd_motion.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <span>
#include <stdexcept>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <glm/geometric.hpp>

#include "retarget/scene/crowd.h"
#include "retarget/method/curve_mirror.h"
#include "retarget/method/reach.h"
#include "retarget/scene/scene.h"

namespace crowd::retarget {
namespace {

constexpr float kPi = std::numbers::pi_v<float>;

std::string text(glm::vec3 p) { return std::to_string(p.x) + " " + std::to_string(p.y) + " " + std::to_string(p.z); }

void expect_near(glm::vec3 actual, glm::vec3 expected, float tolerance, const std::string& what = "") {
  EXPECT_LE(glm::distance(actual, expected), tolerance) << what << ": " << text(actual) << " vs " << text(expected);
}

// The inverse of character_to_world.
glm::vec3 world_to_character(const Character& character, glm::vec3 world) {
  const glm::vec3 d = world - character.position;
  const float c = std::cos(character.yaw);
  const float s = std::sin(character.yaw);
  return {c * d.x - s * d.z, d.y, s * d.x + c * d.z};
}

std::vector<CharacterRetarget> retargets_of(const CrowdMotion& motion, const Character& character) {
  std::vector<CharacterRetarget> retargets;
  for (std::size_t d = 0; d < motion.drives(character.kind).size(); ++d) retargets.push_back(motion.make_drive(character, d));
  return retargets;
}

TEST(CharacterToWorld, TurnsByYawAboutPlusYThenTranslates) {
  Character c;
  c.position = {3.0f, 0.5f, -2.0f};
  c.yaw = kPi / 2;
  // A quarter turn about +Y takes +Z to +X and +X to −Z (right-handed).
  expect_near(character_to_world(c, {0, 0, 1}), c.position + glm::vec3(1, 0, 0), 1e-6f);
  expect_near(character_to_world(c, {1, 0, 0}), c.position + glm::vec3(0, 0, -1), 1e-6f);
  expect_near(character_to_world(c, {0, 2, 0}), c.position + glm::vec3(0, 2, 0), 1e-6f);
  c.yaw = 0.7f;
  const glm::vec3 p(0.3f, 1.1f, -0.4f);
  expect_near(world_to_character(c, character_to_world(c, p)), p, 1e-6f);
}

TEST(PoseCharacter, WithoutMotionEveryoneStandsAtRestTurnedAndPlaced) {
  const Scene scene = parse_scene(R"({"seed": 12, "characters": {"count": 30, "facing_jitter_deg": 180,
      "kinds": [{"skeleton": "humanoid"}, {"skeleton": "tentacle", "links": 5}],
      "layout": {"jitter": 0.5}, "limbs": [{"chains": ["left_arm", "tentacle"], "scale": {"min": 0.5, "max": 1.5}}]}})",
                                  "s.json");
  const CrowdMotion motion(scene);
  EXPECT_FALSE(motion.enabled());
  const auto crowd = generate_crowd(scene.characters, scene.seed, scene.motion);
  for (const Character& c : crowd) {
    const Skeleton& skeleton = scene.characters.kinds[static_cast<std::size_t>(c.kind)].skeleton;
    ASSERT_TRUE(motion.drives(c.kind).empty());
    std::vector<glm::vec3> joints(skeleton.joints.size());
    pose_character(motion, c, {}, 0.37f, joints, {});
    const auto rest = skeleton.rest_positions(character_proportions(scene.characters, c));
    for (std::size_t j = 0; j < joints.size(); ++j)
      expect_near(joints[j], character_to_world(c, rest[j]), 1e-5f, skeleton.joints[j].name);
    // Scene time does not matter at rest.
    std::vector<glm::vec3> later(joints.size());
    pose_character(motion, c, {}, 5.0f, later, {});
    EXPECT_EQ(later, joints);
  }
}

TEST(PoseCharacter, SpansThatDoNotFitTheKindAreRejected) {
  const Scene scene = builtin_scene("default");
  const CrowdMotion motion(scene);
  const auto crowd = generate_crowd(scene.characters, scene.seed, scene.motion);
  const Character& c = crowd[0];
  const auto retargets = retargets_of(motion, c);
  const std::size_t n = scene.characters.kinds[0].skeleton.joints.size();
  std::vector<glm::vec3> joints(n), short_joints(n - 1);
  std::vector<DrivePose> drives(retargets.size()), one_drive(1);
  EXPECT_THROW(pose_character(motion, c, retargets, 0.0f, short_joints, drives), std::invalid_argument);
  EXPECT_THROW(pose_character(motion, c, retargets, 0.0f, joints, one_drive), std::invalid_argument);
  EXPECT_THROW(pose_character(motion, c, std::span<const CharacterRetarget>(retargets).first(1), 0.0f, joints, drives),
               std::invalid_argument);
  EXPECT_NO_THROW(pose_character(motion, c, retargets, 0.0f, joints, drives));
}

class DefaultSceneMotion : public ::testing::Test {
 protected:
  DefaultSceneMotion()
      : scene_(builtin_scene("default")),
        motion_(scene_),
        crowd_(generate_crowd(scene_.characters, scene_.seed, scene_.motion)),
        skeleton_(scene_.characters.kinds.at(0).skeleton),
        left_(*skeleton_.find_chain("left_arm")),
        right_(*skeleton_.find_chain("right_arm")) {}

  // Characters across the crowd, and the frames of the render plus some times between them.
  std::vector<std::size_t> sampled_characters() const {
    std::vector<std::size_t> indices;
    for (std::size_t i = 0; i < crowd_.size(); i += 7) indices.push_back(i);
    return indices;
  }
  std::vector<float> sampled_times() const {
    std::vector<float> times;
    for (int frame = scene_.render.first_frame; frame <= scene_.render.last_frame; frame += 4)
      times.push_back(frame_seconds(scene_.render, frame));
    times.push_back(0.123f);
    times.push_back(3.7f);
    return times;
  }

  Scene scene_;
  CrowdMotion motion_;
  std::vector<Character> crowd_;
  const Skeleton& skeleton_;
  const Chain& left_;
  const Chain& right_;
};

TEST_F(DefaultSceneMotion, DrivesTheLeftArmAndTheMirroredRightArm) {
  ASSERT_TRUE(motion_.enabled());
  const auto drives = motion_.drives(0);
  ASSERT_EQ(drives.size(), 2u);
  EXPECT_EQ(skeleton_.chains[static_cast<std::size_t>(drives[0].chain)].name, "left_arm");
  EXPECT_FALSE(drives[0].mirrored);
  EXPECT_EQ(skeleton_.chains[static_cast<std::size_t>(drives[1].chain)].name, "right_arm");
  EXPECT_TRUE(drives[1].mirrored);
  // The mirrored curve is the stored one reflected.
  const VectorCurve& stored = motion_.curve(false);
  const VectorCurve& mirrored = motion_.curve(true);
  ASSERT_EQ(mirrored.vertices.size(), stored.vertices.size());
  for (std::size_t v = 0; v < stored.vertices.size(); ++v)
    EXPECT_EQ(mirrored.vertices[v].position, mirror_x(stored.vertices[v].position));
}

TEST_F(DefaultSceneMotion, TheRightArmMirrorsTheLeftWhenTheArmsAreEqual) {
  std::vector<glm::vec3> joints(skeleton_.joints.size());
  std::vector<DrivePose> drives(2);
  int compared = 0;
  for (const std::size_t i : sampled_characters()) {
    const Character& c = crowd_[i];
    const Proportions p = character_proportions(scene_.characters, c);
    // The default scene scales both arms by one shared factor, so every humanoid qualifies;
    // check it rather than assume it.
    bool equal_arms = true;
    for (std::size_t b = 0; b < left_.joints.size(); ++b)
      equal_arms = equal_arms && p.bone_scale[static_cast<std::size_t>(left_.joints[b])] ==
                                     p.bone_scale[static_cast<std::size_t>(right_.joints[b])];
    if (!equal_arms) continue;
    const auto retargets = retargets_of(motion_, c);
    for (const float t : sampled_times()) {
      pose_character(motion_, c, retargets, t, joints, drives);
      for (std::size_t b = 0; b < left_.joints.size(); ++b) {
        const glm::vec3 l = world_to_character(c, joints[static_cast<std::size_t>(left_.joints[b])]);
        const glm::vec3 r = world_to_character(c, joints[static_cast<std::size_t>(right_.joints[b])]);
        expect_near(r, mirror_x(l), 1e-5f, "character " + std::to_string(i) + " at " + std::to_string(t) + " joint " +
                                               std::to_string(b));
      }
      expect_near(world_to_character(c, drives[1].target_world), mirror_x(world_to_character(c, drives[0].target_world)),
                  1e-5f, "targets");
      EXPECT_EQ(drives[0].ik.status, drives[1].ik.status);
      EXPECT_EQ(drives[0].clamped, drives[1].clamped);
      ++compared;
    }
  }
  EXPECT_GT(compared, 500);
}

TEST_F(DefaultSceneMotion, TheArmsActuallyMove) {
  // The wave is no rest pose: the left hand travels over a loop.
  const Character& c = crowd_[0];
  const auto retargets = retargets_of(motion_, c);
  std::vector<glm::vec3> joints(skeleton_.joints.size());
  std::vector<DrivePose> drives(2);
  const auto hand = static_cast<std::size_t>(left_.joints.back());
  pose_character(motion_, c, retargets, 0.0f, joints, drives);
  const glm::vec3 first = joints[hand];
  float farthest = 0.0f;
  for (const float t : sampled_times()) {
    pose_character(motion_, c, retargets, t, joints, drives);
    farthest = std::max(farthest, glm::distance(joints[hand], first));
  }
  EXPECT_GT(farthest, 0.1f * c.scale);
}

TEST_F(DefaultSceneMotion, TargetsAreWithinReachAndAreTheStepTargetsInTheWorld) {
  std::vector<glm::vec3> joints(skeleton_.joints.size());
  std::vector<DrivePose> drives(2);
  for (const std::size_t i : sampled_characters()) {
    const Character& c = crowd_[i];
    const auto retargets = retargets_of(motion_, c);
    const auto specs = motion_.drives(c.kind);
    for (const float t : sampled_times()) {
      pose_character(motion_, c, retargets, t, joints, drives);
      for (std::size_t d = 0; d < specs.size(); ++d) {
        SCOPED_TRACE("character " + std::to_string(i) + " at " + std::to_string(t) + " drive " + std::to_string(d));
        const CharacterRetarget& retarget = retargets[d];
        const Chain& chain = skeleton_.chains[static_cast<std::size_t>(specs[d].chain)];
        // The step, run on its own: pose_character reports its target in the world.
        std::vector<glm::vec3> positions(chain.joints.size());
        std::vector<glm::quat> local(chain.joints.size()), global(chain.joints.size());
        const RetargetStep step = retarget_step(motion_.curve(specs[d].mirrored), retarget, t, positions, local, global);
        EXPECT_EQ(drives[d].target_world, character_to_world(c, step.target));
        EXPECT_EQ(drives[d].clamped, step.clamped);
        EXPECT_EQ(drives[d].ik.status, step.ik.status);
        EXPECT_EQ(drives[d].ik.error, step.ik.error);
        // Within the chain's reach about its root (the clamp's tolerance is relative).
        const ReachLimits reach = chain_reach(retarget.rig.lengths);
        const float distance = glm::distance(step.target, retarget.chain_root);
        EXPECT_LE(distance, reach.max_reach * (1.0f + 1e-5f));
        EXPECT_GE(distance, reach.min_reach * (1.0f - 1e-5f));
        // The chain root stays where the skeleton puts it; the chain's joints are the solved ones.
        const auto root = static_cast<std::size_t>(chain.joints[0]);
        expect_near(world_to_character(c, joints[root]), retarget.chain_root, 1e-5f, "chain root");
        for (std::size_t k = 1; k < chain.joints.size(); ++k)
          expect_near(joints[static_cast<std::size_t>(chain.joints[k])], character_to_world(c, positions[k]), 1e-5f,
                      "chain joint");
        // A reached target is where the hand is.
        if (step.ik.status == IkStatus::Reached) {
          EXPECT_LE(glm::distance(joints[static_cast<std::size_t>(chain.joints.back())], drives[d].target_world),
                    scene_.motion.tolerance + 1e-5f);
        }
      }
    }
  }
}

TEST_F(DefaultSceneMotion, BonesKeepTheirLengths) {
  std::vector<glm::vec3> joints(skeleton_.joints.size());
  std::vector<DrivePose> drives(2);
  for (const std::size_t i : sampled_characters()) {
    const Character& c = crowd_[i];
    const auto retargets = retargets_of(motion_, c);
    const std::vector<glm::vec3> offsets = skeleton_.rest_offsets(character_proportions(scene_.characters, c));
    pose_character(motion_, c, retargets, 1.1f, joints, drives);
    for (std::size_t j = 1; j < joints.size(); ++j) {
      const auto parent = static_cast<std::size_t>(skeleton_.joints[j].parent);
      EXPECT_NEAR(glm::distance(joints[j], joints[parent]), glm::length(offsets[j]), 1e-5f) << skeleton_.joints[j].name;
    }
  }
}

}  // namespace
}  // namespace crowd::retarget

namespace {

using namespace crowd::retarget;

// The overload for callers that keep rest offsets and scratch (crowd bench's CPU reference)
// poses exactly as the one that works them out, with one scratch reused across kinds of
// different sizes.
TEST(PoseCharacter, KeptOffsetsAndReusedScratchPoseBitForBit) {
  const Scene scene = parse_scene(R"({"seed": 5, "characters": {"count": 40, "kinds": [
      {"skeleton": "humanoid", "chain": "left_arm", "mirror_chain": "right_arm"},
      {"skeleton": "tentacle", "links": {"min": 2, "max": 9}}]},
      "motion": {"curve": ")" CROWD_SOURCE_DIR R"(/scenes/curves/hand_wave.json"}})",
                                  "s.json");
  const auto crowd = generate_crowd(scene.characters, scene.seed, scene.motion);
  const CrowdMotion motion(scene);
  PoseScratch scratch;
  for (const Character& c : crowd) {
    const auto& skeleton = scene.characters.kinds[static_cast<std::size_t>(c.kind)].skeleton;
    const auto retargets = retargets_of(motion, c);
    const auto offsets = skeleton.rest_offsets(character_proportions(scene.characters, c));
    std::vector<glm::vec3> expected(skeleton.joints.size()), actual(skeleton.joints.size());
    std::vector<DrivePose> expected_drives(retargets.size()), actual_drives(retargets.size());
    pose_character(motion, c, retargets, 0.8f, expected, expected_drives);
    pose_character(motion, c, retargets, offsets, 0.8f, actual, actual_drives, scratch);
    EXPECT_EQ(actual, expected);
    for (std::size_t d = 0; d < retargets.size(); ++d) EXPECT_EQ(actual_drives[d].target_world, expected_drives[d].target_world);
  }
}

}  // namespace
