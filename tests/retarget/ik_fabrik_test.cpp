#include "retarget/ik/ik_fabrik.h"

#include <cmath>
#include <stdexcept>
#include <vector>

#include <gtest/gtest.h>
#include <glm/geometric.hpp>

#include "retarget/ik/direction_math.h"
#include "tests/retarget/ik_test_support.h"

namespace crowd::retarget {
namespace {

using test::kPi;
using test::Random;
using test::run;
using test::Solved;
using test::TestChain;
using test::kX;
using test::kY;
using test::kZ;
using test::upright;

TEST(Fabrik, AChainAlreadyOnTheTargetTakesNoIteration) {
  const TestChain chain = upright(3);
  const Solved s = run(solve_fabrik, chain, glm::vec3(0, 3, 0), IkOptions{});
  EXPECT_EQ(s.result.status, IkStatus::Reached);
  EXPECT_EQ(s.result.iterations, 0);
  EXPECT_EQ(s.result.error, 0.0f);
}

TEST(Fabrik, ReachesATargetBesideTheChain) {
  const TestChain chain = upright(3);
  const glm::vec3 target(1.5f, 1.5f, 0.0f);
  const IkOptions options{1e-5f, 64};
  const Solved s = run(solve_fabrik, chain, target, options);
  test::expect_valid_pose(chain, s, target, options);
  EXPECT_EQ(s.result.status, IkStatus::Reached);
  EXPECT_GT(s.result.iterations, 0);
  // Everything stays in the plane of the chain and the target.
  for (const glm::vec3& p : s.positions) EXPECT_NEAR(p.z, 0.0f, 1e-6f);
}

TEST(Fabrik, ReachesEveryReachableTargetOfRandomChains) {
  // From a random zigzag rest pose, up to 98 % of the reach. FABRIK converges linearly and slows
  // down near the ends of the reach: a few of these need a few hundred iterations, most fewer
  // than 8. The default cap of 32 is for frames that start from the previous frame's pose.
  const int most = test::check_reaches_reachable_targets(solve_fabrik, 1e-4f, 1000, 0.98f, 7, 1500);
  EXPECT_GT(most, 32);  // the hard cases are in the sample
}

TEST(Fabrik, UnreachableTargetsStretchTheChainStraightWithoutIterating) {
  const TestChain chain = upright(3);
  const glm::vec3 target(0, 0, 10);
  const Solved s = run(solve_fabrik, chain, target, IkOptions{});
  EXPECT_EQ(s.result.status, IkStatus::OutOfReach);
  EXPECT_EQ(s.result.iterations, 0);
  EXPECT_NEAR(s.result.error, 7.0f, 1e-6f);
  for (int i = 0; i <= 3; ++i)
    EXPECT_NEAR(glm::distance(s.positions[static_cast<std::size_t>(i)], glm::vec3(0, 0, i)), 0.0f, 1e-6f);
}

TEST(Fabrik, TargetsInsideTheMinimumReachAreOutOfReach) {
  TestChain chain = upright(3);
  chain.lengths = {2.0f, 0.5f, 0.5f};  // min reach 1
  const glm::vec3 target(0.3f, 0.2f, 0.0f);
  const IkOptions options{1e-4f, 64};
  const Solved s = run(solve_fabrik, chain, target, options);
  test::expect_valid_pose(chain, s, target, options);
  EXPECT_EQ(s.result.status, IkStatus::OutOfReach);
  EXPECT_NEAR(s.result.error, 1.0f - glm::length(target), 1e-3f);  // as near as it goes
}

TEST(Fabrik, TargetOnTheRoot) {
  TestChain chain = upright(4, 0.5f);
  const IkOptions options{1e-4f, 64};
  const Solved s = run(solve_fabrik, chain, glm::vec3(0.0f), options);
  test::expect_valid_pose(chain, s, glm::vec3(0.0f), options);
  EXPECT_EQ(s.result.status, IkStatus::Reached);
}

TEST(Fabrik, AStraightChainBendsTowardATargetOnItsOwnLine) {
  const TestChain chain = upright(4, 0.5f);
  for (const glm::vec3 target : {glm::vec3(0, 1.2f, 0), glm::vec3(0, -1.0f, 0), glm::vec3(0, 0.3f, 0)}) {
    const IkOptions options{1e-4f, 64};
    const Solved s = run(solve_fabrik, chain, target, options);
    test::expect_valid_pose(chain, s, target, options);
    EXPECT_EQ(s.result.status, IkStatus::Reached) << target.y;
  }
}

TEST(Fabrik, ZeroLengthBonesStayTogether) {
  TestChain chain = upright(4, 0.5f);
  chain.lengths[1] = 0.0f;
  chain.lengths[3] = 0.0f;
  const glm::vec3 target(0.6f, 0.5f, 0.2f);
  const IkOptions options{1e-4f, 64};
  const Solved s = run(solve_fabrik, chain, target, options);
  test::expect_valid_pose(chain, s, target, options);
  EXPECT_EQ(s.result.status, IkStatus::Reached);
  EXPECT_EQ(s.positions[1], s.positions[2]);
  EXPECT_EQ(s.positions[3], s.positions[4]);
}

TEST(Fabrik, ADegenerateSeedStillSolves) {
  const TestChain chain = upright(3);
  const glm::vec3 target(1, 1, 1);
  const IkOptions options{1e-4f, 64};
  const Solved s = run(solve_fabrik, chain, target, options, std::vector<glm::vec3>(4, glm::vec3(0.0f)));
  test::expect_valid_pose(chain, s, target, options);
  EXPECT_EQ(s.result.status, IkStatus::Reached);
}

TEST(Fabrik, ReportsTheIterationCap) {
  const TestChain chain = upright(6, 0.3f);
  const glm::vec3 target(1.2f, 0.6f, 0.3f);
  const IkOptions options{1e-7f, 1};
  const Solved s = run(solve_fabrik, chain, target, options);
  test::expect_valid_pose(chain, s, target, options);
  EXPECT_EQ(s.result.status, IkStatus::IterationCap);
  EXPECT_EQ(s.result.iterations, 1);
}

TEST(Fabrik, AHingeKeepsTheElbowInItsPlaneAndRange) {
  // The paper's arm: shoulder free, elbow a hinge about +Z bending 0 … 170°.
  TestChain arm;
  arm.lengths = {0.3f, 0.25f};
  arm.rest_directions = {kX, kX};
  arm.limits = {JointLimit{}, JointLimit{LimitKind::Hinge, kZ, 0.0f, 170.0f * kPi / 180.0f}};
  const IkOptions options{1e-5f, 64};
  for (const glm::vec3 target :
       {glm::vec3(0.3f, 0.2f, 0), glm::vec3(-0.2f, -0.3f, 0), glm::vec3(0.1f, 0.1f, 0.3f)}) {
    const Solved s = run(solve_fabrik, arm, target, options);
    test::expect_valid_pose(arm, s, target, options);
    EXPECT_EQ(s.result.status, IkStatus::Reached) << target.x;
  }
  // Bending the elbow backwards is not allowed: a target only reachable that way is reached by
  // swinging the shoulder instead (same distance), so the elbow angle is positive.
  const Solved s = run(solve_fabrik, arm, glm::vec3(0.2f, 0.3f, 0), options);
  EXPECT_EQ(s.result.status, IkStatus::Reached);
  const glm::vec3 upper = s.positions[1] - s.positions[0], lower = s.positions[2] - s.positions[1];
  EXPECT_GT(glm::cross(upper, lower).z, 0.0f);
}

TEST(Fabrik, AConeTurnsTheLimitedTentacleAway) {
  // Two upright bones, the first at most 10° off vertical: a target low beside it is limited.
  TestChain chain = upright(2);
  chain.limits = {JointLimit{LimitKind::Cone, kY, 0.0f, 10.0f * kPi / 180.0f}, JointLimit{}};
  const glm::vec3 target(1.5f, 0.2f, 0.0f);
  const IkOptions options{1e-4f, 64};
  const Solved s = run(solve_fabrik, chain, target, options);
  test::expect_valid_pose(chain, s, target, options);
  EXPECT_EQ(s.result.status, IkStatus::Limited);
}

TEST(Fabrik, LimitedRandomChainsMeetEveryLimitAndMostlyReach) {
  const int count = 300;
  const int reached = test::check_limited_chains(solve_fabrik, 1e-3f, 64, 8, count);
  // A solve ends at the first pass against a limit that brings the effector no closer
  // (retarget/ik/ik_chain.h, kStuckPasses): the price of a result that is a stable function of the
  // input, which the GPU crowd's parity with this reference needs. Letting solves run through
  // such passes reached 260 of these 300 chains; stopping reaches 189. Below 180 is a regression.
  EXPECT_GE(reached, count * 6 / 10);
}

TEST(Fabrik, CommutesWithTranslatedRotatedScaledAndMirroredParents) {
  test::check_commutes_with_parents(solve_fabrik, 1e-6f, 64, 1e-3f, 9, 40);
}

TEST(Fabrik, IsDeterministic) { test::check_deterministic(solve_fabrik, 10, 100); }

TEST(Fabrik, DegenerateInputsNeverGiveNaN) { test::check_never_nan(solve_fabrik); }

TEST(Fabrik, RejectsMismatchedSpans) {
  const TestChain chain = upright(3);
  std::vector<glm::vec3> positions(3);
  EXPECT_THROW((void)solve_fabrik(chain.view(), glm::vec3(0), IkOptions{}, positions), std::invalid_argument);
  TestChain bad = chain;
  bad.rest_directions.pop_back();
  positions.resize(4);
  EXPECT_THROW((void)solve_fabrik(bad.view(), glm::vec3(0), IkOptions{}, positions), std::invalid_argument);
}

}  // namespace
}  // namespace crowd::retarget
