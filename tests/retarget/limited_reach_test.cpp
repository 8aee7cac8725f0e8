#include "retarget/method/limited_reach.h"

#include <cmath>
#include <vector>

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#include "retarget/ik/ik_fabrik.h"
#include "retarget/ik/ik_two_bone.h"
#include "retarget/scene/skeleton.h"

namespace crowd::retarget {
namespace {

constexpr float kPi = 3.14159265358979f;
const IkOptions kSceneIk{1e-5f, 64};  // a scene's defaults (scenes/README.md, motion)

ChainRig tentacle(int links) {
  const Skeleton skeleton = make_tentacle(links);
  return make_chain_rig(skeleton, skeleton.chains.front());
}

TEST(LimitedReach, ClosedFormsAreReturnedAsTheyAre) {
  const Skeleton arm = builtin_skeleton("arm2").value();
  const ChainRig rig = make_chain_rig(arm, arm.chains.front());
  const glm::vec3 pole(0, -1, 0);
  const ReachLimits two_bone = solver_reach(rig, ChainSolverKind::TwoBone, pole, kSceneIk);
  const ReachLimits exact = two_bone_reach(rig.view(), pole);
  EXPECT_EQ(two_bone.min_reach, exact.min_reach);
  EXPECT_EQ(two_bone.max_reach, exact.max_reach);
  EXPECT_EQ(two_bone.max_angle, kAllDirections);
  // A chain without limits reaches its length shell in every direction, whatever the solver.
  ChainRig free = tentacle(6);
  for (JointLimit& limit : free.limits) limit.kind = LimitKind::None;
  const ReachLimits shell = solver_reach(free, ChainSolverKind::Fabrik, pole, kSceneIk);
  EXPECT_FLOAT_EQ(shell.max_reach, 1.2f);
  EXPECT_EQ(shell.min_reach, 0.0f);
  EXPECT_EQ(shell.max_angle, kAllDirections);
  EXPECT_EQ(shell.min_angle, 0.0f);
}

// Points spread through a sector, independent of the estimate's own check points.
std::vector<glm::vec3> spread_through(const ReachLimits& reach, int count) {
  std::vector<glm::vec3> points;
  const glm::vec3 first = glm::normalize(glm::cross(reach.axis, glm::vec3(0.3f, 0.1f, 0.9f)));
  const glm::vec3 second = glm::cross(reach.axis, first);
  for (int i = 0; i < count; ++i) {
    const float u = std::fmod(0.5f + float(i) * 0.381966f, 1.0f);
    const float v = std::fmod(0.25f + float(i) * 0.5698403f, 1.0f);
    const float w = std::fmod(float(i) * 0.2247f, 1.0f);
    const float cosine = std::cos(reach.min_angle) - v * (std::cos(reach.min_angle) - std::cos(reach.max_angle));
    const float polar = std::acos(cosine);
    const glm::vec3 direction = reach.axis * cosine +
                                (first * std::cos(2.0f * kPi * w) + second * std::sin(2.0f * kPi * w)) * std::sin(polar);
    points.push_back(direction * (reach.min_reach + u * (reach.max_reach - reach.min_reach)));
  }
  return points;
}

TEST(LimitedReach, TentaclesReachWhatTheirSectorHolds) {
  // 35° cones at every joint: the bone lengths' shell, every direction, overstates the reach; the
  // estimate must be smaller, and FABRIK from rest must reach (almost) every point inside it.
  for (const int links : {3, 5, 8, 12, 16}) {
    const ChainRig rig = tentacle(links);
    const ReachLimits reach = solver_reach(rig, ChainSolverKind::Fabrik, glm::vec3(0, 0, 1), kSceneIk);
    const float length = 0.2f * float(links);
    SCOPED_TRACE(links);
    EXPECT_LT(reach.max_reach, length);
    EXPECT_LT(reach.max_angle - reach.min_angle, kPi);
    EXPECT_GT(reach.max_reach - reach.min_reach, 0.02f * length);
    EXPECT_NEAR(glm::length(reach.axis - glm::vec3(0, 1, 0)), 0.0f, 1e-6f);
    int missed = 0;
    const auto points = spread_through(reach, 200);
    for (const glm::vec3& target : points) {
      std::vector<glm::vec3> positions = rig.rest_positions;
      for (glm::vec3& p : positions) p -= rig.rest_positions.front();
      if (solve_fabrik(rig.view(), target, kSceneIk, positions).error > kSceneIk.tolerance) ++missed;
    }
    EXPECT_LE(missed, 4) << "of 200 points inside [" << reach.min_reach << ", " << reach.max_reach << "] m, "
                         << reach.min_angle * 180.0f / kPi << "-" << reach.max_angle * 180.0f / kPi << " deg";
  }
}

TEST(LimitedReach, IsDeterministicAndScalesWithTheChain) {
  const ChainRig rig = tentacle(7);
  const ReachLimits a = solver_reach(rig, ChainSolverKind::Fabrik, glm::vec3(0, 0, 1), kSceneIk);
  const ReachLimits b = solver_reach(rig, ChainSolverKind::Fabrik, glm::vec3(0, 0, 1), kSceneIk);
  EXPECT_EQ(a.min_reach, b.min_reach);
  EXPECT_EQ(a.max_reach, b.max_reach);
  EXPECT_EQ(a.min_angle, b.min_angle);
  EXPECT_EQ(a.max_angle, b.max_angle);
  // Twice as long, the same shape: the tolerance is in metres, so the estimate is only nearly
  // scale invariant; what a crowd does with it (scale the template) stays inside the real reach.
  ChainRig twice = rig;
  for (float& l : twice.lengths) l *= 2.0f;
  for (glm::vec3& p : twice.rest_positions) p *= 2.0f;
  const ReachLimits direct = solver_reach(twice, ChainSolverKind::Fabrik, glm::vec3(0, 0, 1), kSceneIk);
  const ReachLimits scaled = scaled_reach(a, 2.0f);
  EXPECT_NEAR(scaled.min_reach, direct.min_reach, 0.1f * (direct.max_reach - direct.min_reach));
  EXPECT_NEAR(scaled.max_reach, direct.max_reach, 0.1f * (direct.max_reach - direct.min_reach));
}

}  // namespace
}  // namespace crowd::retarget
