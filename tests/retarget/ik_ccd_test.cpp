#include "retarget/ik/ik_ccd.h"

#include <cmath>
#include <stdexcept>
#include <vector>

#include <gtest/gtest.h>
#include <glm/geometric.hpp>

#include "tests/retarget/ik_test_support.h"

namespace crowd::retarget {
namespace {

using test::kPi;
using test::run;
using test::Solved;
using test::TestChain;
using test::kX;
using test::kY;
using test::kZ;
using test::upright;

TEST(Ccd, TurnsTheLastBoneAtTheTargetFirst) {
  // One sweep: the second bone turns to point the effector at the target, then the first.
  const TestChain chain = upright(2);
  const glm::vec3 target(1.0f, 1.0f, 0.0f);
  const Solved s = run(solve_ccd, chain, target, IkOptions{1e-5f, 1});
  EXPECT_EQ(s.result.iterations, 1);
  EXPECT_EQ(s.result.status, IkStatus::Reached);  // the elbow turns by 90°, the shoulder not at all
  EXPECT_NEAR(glm::distance(s.positions[1], glm::vec3(0, 1, 0)), 0.0f, 1e-6f);
  EXPECT_NEAR(glm::distance(s.positions[2], target), 0.0f, 1e-6f);
}

TEST(Ccd, ReachesATargetBesideTheChain) {
  const TestChain chain = upright(3);
  const glm::vec3 target(1.5f, 1.5f, 0.0f);
  const IkOptions options{1e-5f, 200};
  const Solved s = run(solve_ccd, chain, target, options);
  test::expect_valid_pose(chain, s, target, options);
  EXPECT_EQ(s.result.status, IkStatus::Reached);
  for (const glm::vec3& p : s.positions) EXPECT_NEAR(p.z, 0.0f, 1e-6f);
}

TEST(Ccd, ReachesEveryReachableTargetOfRandomChains) {
  // CCD is slow for long chains near full extension (it curls the joints near the effector
  // first), so this property runs to 90 % of the reach and a looser tolerance than FABRIK's;
  // nearer full extension it stays valid but may run out of iterations.
  test::check_reaches_reachable_targets(solve_ccd, 1e-3f, 5000, 0.9f, 17, 600);
}

TEST(Ccd, UnreachableTargetsStretchTheChainStraightWithoutIterating) {
  const TestChain chain = upright(3);
  const Solved s = run(solve_ccd, chain, glm::vec3(0, 0, 10), IkOptions{});
  EXPECT_EQ(s.result.status, IkStatus::OutOfReach);
  EXPECT_EQ(s.result.iterations, 0);
  EXPECT_NEAR(s.result.error, 7.0f, 1e-6f);
  EXPECT_NEAR(glm::distance(s.positions[3], glm::vec3(0, 0, 3)), 0.0f, 1e-6f);
}

TEST(Ccd, HardCases) {
  const IkOptions options{1e-4f, 500};
  // Inside the minimum reach.
  TestChain chain = upright(3);
  chain.lengths = {2.0f, 0.5f, 0.5f};
  Solved s = run(solve_ccd, chain, glm::vec3(0.3f, 0.2f, 0.0f), options);
  test::expect_valid_pose(chain, s, glm::vec3(0.3f, 0.2f, 0.0f), options);
  EXPECT_EQ(s.result.status, IkStatus::OutOfReach);
  // On the root.
  chain = upright(4, 0.5f);
  s = run(solve_ccd, chain, glm::vec3(0.0f), options);
  test::expect_valid_pose(chain, s, glm::vec3(0.0f), options);
  EXPECT_EQ(s.result.status, IkStatus::Reached);
  // A straight chain and a target on its own line, ahead and behind.
  for (const glm::vec3 target : {glm::vec3(0, 1.2f, 0), glm::vec3(0, -1.0f, 0)}) {
    s = run(solve_ccd, chain, target, options);
    test::expect_valid_pose(chain, s, target, options);
    EXPECT_EQ(s.result.status, IkStatus::Reached) << target.y;
  }
  // Zero-length bones.
  chain.lengths[1] = 0.0f;
  chain.lengths[3] = 0.0f;
  s = run(solve_ccd, chain, glm::vec3(0.6f, 0.5f, 0.2f), options);
  test::expect_valid_pose(chain, s, glm::vec3(0.6f, 0.5f, 0.2f), options);
  EXPECT_EQ(s.result.status, IkStatus::Reached);
  EXPECT_EQ(s.positions[1], s.positions[2]);
  // A degenerate seed.
  chain = upright(3);
  s = run(solve_ccd, chain, glm::vec3(1, 1, 1), options, std::vector<glm::vec3>(4, glm::vec3(0.0f)));
  test::expect_valid_pose(chain, s, glm::vec3(1, 1, 1), options);
  EXPECT_EQ(s.result.status, IkStatus::Reached);
}

TEST(Ccd, ReportsTheIterationCap) {
  const TestChain chain = upright(6, 0.3f);
  const glm::vec3 target(1.2f, 0.6f, 0.3f);
  const IkOptions options{1e-7f, 1};
  const Solved s = run(solve_ccd, chain, target, options);
  test::expect_valid_pose(chain, s, target, options);
  EXPECT_EQ(s.result.status, IkStatus::IterationCap);
}

TEST(Ccd, AHingeElbowReachesTargetsOnEitherSide) {
  TestChain arm;
  arm.lengths = {0.3f, 0.25f};
  arm.rest_directions = {kX, kX};
  arm.limits = {JointLimit{}, JointLimit{LimitKind::Hinge, kZ, 0.0f, 170.0f * kPi / 180.0f}};
  const IkOptions options{1e-5f, 200};
  for (const glm::vec3 target :
       {glm::vec3(0.3f, 0.2f, 0), glm::vec3(-0.2f, -0.3f, 0), glm::vec3(0.2f, 0.3f, 0)}) {
    const Solved s = run(solve_ccd, arm, target, options);
    test::expect_valid_pose(arm, s, target, options);
    EXPECT_EQ(s.result.status, IkStatus::Reached) << target.x;
  }
}

TEST(Ccd, AConeLimitsTheBase) {
  TestChain chain = upright(2);
  chain.limits = {JointLimit{LimitKind::Cone, kY, 0.0f, 10.0f * kPi / 180.0f}, JointLimit{}};
  const glm::vec3 target(1.5f, 0.2f, 0.0f);
  const IkOptions options{1e-4f, 100};
  const Solved s = run(solve_ccd, chain, target, options);
  test::expect_valid_pose(chain, s, target, options);
  EXPECT_EQ(s.result.status, IkStatus::Limited);
}

TEST(Ccd, LimitedRandomChainsMeetEveryLimitAndMostlyReach) {
  const int count = 300;
  const int reached = test::check_limited_chains(solve_ccd, 1e-3f, 64, 18, count);
  EXPECT_GE(reached, count * 8 / 10);
}

TEST(Ccd, CommutesWithTranslatedRotatedScaledAndMirroredParents) {
  test::check_commutes_with_parents(solve_ccd, 1e-6f, 64, 1e-3f, 19, 20);
}

TEST(Ccd, IsDeterministic) { test::check_deterministic(solve_ccd, 20, 60); }

TEST(Ccd, DegenerateInputsNeverGiveNaN) { test::check_never_nan(solve_ccd); }

TEST(Ccd, RejectsMismatchedSpans) {
  const TestChain chain = upright(3);
  std::vector<glm::vec3> positions(5);
  EXPECT_THROW((void)solve_ccd(chain.view(), glm::vec3(0), IkOptions{}, positions), std::invalid_argument);
}

}  // namespace
}  // namespace crowd::retarget
