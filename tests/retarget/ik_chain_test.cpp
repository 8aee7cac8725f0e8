#include "retarget/ik/ik_chain.h"

#include <cmath>
#include <stdexcept>
#include <vector>

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <glm/geometric.hpp>

#include "retarget/ik/direction_math.h"
#include "retarget/ik/ik_fabrik.h"
#include "retarget/scene/skeleton.h"
#include "tests/retarget/ik_test_support.h"

namespace crowd::retarget {
namespace {

using test::kPi;
using test::Random;
using test::TestChain;
using ::testing::ElementsAre;

void expect_near(glm::vec3 a, glm::vec3 b, float tolerance) {
  EXPECT_LE(glm::distance(a, b), tolerance) << a.x << " " << a.y << " " << a.z;
}

// Rotations that are equal as rotations (q and -q).
void expect_same_rotation(glm::quat a, glm::quat b, float tolerance) {
  EXPECT_NEAR(std::fabs(glm::dot(a, b)), 1.0f, tolerance);
}

TEST(IkStatus, HasNames) {
  EXPECT_EQ(to_string(IkStatus::Reached), "reached");
  EXPECT_EQ(to_string(IkStatus::OutOfReach), "out_of_reach");
  EXPECT_EQ(to_string(IkStatus::Limited), "limited");
  EXPECT_EQ(to_string(IkStatus::IterationCap), "iteration_cap");
}

TEST(ChainRotations, RestPoseHasIdentityRotations) {
  Random random(30);
  TestChain chain = test::random_chain(random, 5);
  const auto rest = chain.rest_pose();
  std::vector<glm::quat> local(rest.size()), global(rest.size());
  chain_rotations(chain.view(), rest, local, global);
  for (std::size_t i = 0; i < rest.size(); ++i) {
    expect_same_rotation(local[i], glm::quat(1, 0, 0, 0), 1e-6f);
    expect_same_rotation(global[i], chain.root_frame, 1e-6f);
  }
}

TEST(ChainRotations, GlobalsCarryRestDirectionsOntoTheBonesWithNoTwist) {
  Random random(31);
  for (int c = 0; c < 200; ++c) {
    TestChain chain = test::random_chain(random, random.integer(2, 16));
    chain.root_frame = random.rotation();
    std::vector<glm::vec3> pose{chain.root};
    for (const float l : chain.lengths) pose.push_back(pose.back() + random.direction() * l);
    std::vector<glm::quat> local(pose.size()), global(pose.size());
    chain_rotations(chain.view(), pose, local, global);
    glm::quat parent = chain.root_frame;
    for (std::size_t i = 0; i < chain.lengths.size(); ++i) {
      expect_near(global[i] * chain.rest_directions[i], glm::normalize(pose[i + 1] - pose[i]), 2e-5f);
      expect_same_rotation(global[i], parent * local[i], 1e-5f);
      // Swing only: the local rotation's axis is perpendicular to the rest direction.
      EXPECT_NEAR(glm::dot(glm::vec3(local[i].x, local[i].y, local[i].z), chain.rest_directions[i]), 0.0f,
                  1e-5f);
      parent = global[i];
    }
    expect_same_rotation(local.back(), glm::quat(1, 0, 0, 0), 1e-6f);
    expect_same_rotation(global.back(), global[chain.lengths.size() - 1], 1e-6f);
  }
}

TEST(ChainRotations, AHingeTurnsAboutItsAxisByItsAngle) {
  // The paper's arm with the elbow bent by 60° about +Z and the shoulder turned by 30°.
  TestChain arm;
  arm.lengths = {0.3f, 0.25f};
  arm.rest_directions = {glm::vec3(1, 0, 0), glm::vec3(1, 0, 0)};
  const glm::vec3 upper = rotate_about(glm::vec3(1, 0, 0), glm::vec3(0, 0, 1), 30.0f * kPi / 180.0f);
  const glm::vec3 lower = rotate_about(upper, glm::vec3(0, 0, 1), 60.0f * kPi / 180.0f);
  const std::vector<glm::vec3> pose{glm::vec3(0), 0.3f * upper, 0.3f * upper + 0.25f * lower};
  std::vector<glm::quat> local(3), global(3);
  chain_rotations(arm.view(), pose, local, global);
  expect_same_rotation(local[0], glm::angleAxis(30.0f * kPi / 180.0f, glm::vec3(0, 0, 1)), 1e-6f);
  expect_same_rotation(local[1], glm::angleAxis(60.0f * kPi / 180.0f, glm::vec3(0, 0, 1)), 1e-6f);
  expect_same_rotation(global[1], glm::angleAxis(90.0f * kPi / 180.0f, glm::vec3(0, 0, 1)), 1e-6f);
}

TEST(ChainRotations, ARotatedParentFrameLeavesLocalRotationsAlone) {
  Random random(32);
  TestChain chain = test::random_chain(random, 6);
  const glm::vec3 target = chain.root + glm::vec3(0.3f, 0.4f, -0.2f);
  const IkOptions options{1e-6f, 200};
  const test::Solved original = test::run(solve_fabrik, chain, target, options);
  const glm::quat turn = random.rotation();
  TestChain turned = chain;
  turned.root_frame = turn * chain.root_frame;
  std::vector<glm::vec3> seed = chain.rest_pose();
  for (glm::vec3& p : seed) p = chain.root + turn * (p - chain.root);
  const test::Solved moved =
      test::run(solve_fabrik, turned, chain.root + turn * (target - chain.root), options, seed);
  std::vector<glm::quat> local_a(7), global_a(7), local_b(7), global_b(7);
  chain_rotations(chain.view(), original.positions, local_a, global_a);
  chain_rotations(turned.view(), moved.positions, local_b, global_b);
  for (std::size_t i = 0; i < 7; ++i) {
    expect_same_rotation(local_a[i], local_b[i], 1e-4f);
    expect_same_rotation(turn * global_a[i], global_b[i], 1e-4f);
  }
}

TEST(ChainRotations, ZeroLengthBonesTurnNothingAndSpanSizesAreChecked) {
  TestChain chain;
  chain.lengths = {1.0f, 0.0f, 1.0f};
  chain.rest_directions = {glm::vec3(0, 1, 0), glm::vec3(0, 1, 0), glm::vec3(0, 1, 0)};
  const std::vector<glm::vec3> pose{glm::vec3(0), glm::vec3(1, 0, 0), glm::vec3(1, 0, 0), glm::vec3(2, 0, 0)};
  std::vector<glm::quat> local(4), global(4);
  chain_rotations(chain.view(), pose, local, global);
  expect_same_rotation(local[1], glm::quat(1, 0, 0, 0), 1e-6f);
  expect_same_rotation(local[2], glm::quat(1, 0, 0, 0), 1e-6f);  // already along +X in its frame
  std::vector<glm::quat> short_span(3);
  EXPECT_THROW(chain_rotations(chain.view(), pose, short_span, global), std::invalid_argument);
}

TEST(ChainRig, IsBuiltFromASkeletonChainWithProportions) {
  // The humanoid's arm chains are two bones (upper_arm, forearm, hand) since the arms became
  // what the two-bone solver drives: the shoulder is no longer part of the chain, so the rig has
  // two lengths, three joints, and the elbow hinge bounds bone 1 (forearm to hand).
  const Skeleton humanoid = builtin_skeleton("humanoid").value();
  const Chain& arm = *humanoid.find_chain("left_arm");
  ASSERT_EQ(arm.joints.size(), 3u);
  EXPECT_EQ(arm.joints.front(), humanoid.find("left_upper_arm"));
  EXPECT_EQ(arm.joints.back(), humanoid.find("left_hand"));
  Proportions proportions = uniform_proportions(humanoid, 1.0f);
  proportions.bone_scale[static_cast<std::size_t>(humanoid.find("left_forearm"))] =
      1.2f;  // a longer upper arm (the bone that ends at the forearm joint)
  const ChainRig rig = make_chain_rig(humanoid, arm, proportions);
  ASSERT_EQ(rig.lengths.size(), 2u);
  EXPECT_NEAR(rig.lengths[0], 1.2f * glm::length(glm::vec3(0.166f, -0.238f, -0.01f)), 1e-6f);
  EXPECT_NEAR(rig.lengths[1], glm::length(glm::vec3(0.149f, -0.213f, 0.03f)), 1e-6f);
  ASSERT_EQ(rig.rest_positions.size(), 3u);
  const auto rest = humanoid.rest_positions(proportions);
  EXPECT_EQ(rig.rest_positions[0], rest[static_cast<std::size_t>(humanoid.find("left_upper_arm"))]);
  EXPECT_EQ(rig.rest_positions[2], rest[static_cast<std::size_t>(humanoid.find("left_hand"))]);
  ASSERT_EQ(rig.limits.size(), 2u);
  EXPECT_EQ(rig.limits[1].kind, LimitKind::Hinge);  // the elbow, on the bone to the hand
  EXPECT_EQ(rig.limits[0].kind, LimitKind::None);
  for (std::size_t i = 0; i < 2; ++i)
    expect_near(rig.rest_positions[i + 1] - rig.rest_positions[i], rig.rest_directions[i] * rig.lengths[i],
                1e-6f);
  // The rest pose is a valid seed, and solving for where the hand already is changes nothing.
  std::vector<glm::vec3> positions = rig.rest_positions;
  const IkResult result = solve_fabrik(rig.view(), rig.rest_positions[2], IkOptions{}, positions);
  EXPECT_EQ(result.status, IkStatus::Reached);
  EXPECT_EQ(result.iterations, 0);
}

TEST(ChainRig, TheHumanoidArmReachesForward) {
  const Skeleton humanoid = builtin_skeleton("humanoid").value();
  const ChainRig rig = make_chain_rig(humanoid, *humanoid.find_chain("right_arm"));
  // A point in front of the chest, a little to the right: the elbow must bend within its hinge.
  // (Joint 0, the upper arm joint at the shoulder, is the chain root now that the arm chain is
  // upper_arm, forearm, hand; it was joint 1 when the shoulder joint led the chain.)
  const glm::vec3 target = rig.rest_positions[0] + glm::vec3(-0.05f, -0.1f, 0.35f);
  std::vector<glm::vec3> positions = rig.rest_positions;
  const IkOptions options{1e-4f, 64};
  const IkResult result = solve_fabrik(rig.view(), target, options, positions);
  EXPECT_EQ(result.status, IkStatus::Reached) << result.error;
}

}  // namespace
}  // namespace crowd::retarget
