#include "retarget/ik/ik_two_bone.h"

#include <array>
#include <cmath>
#include <stdexcept>
#include <vector>

#include <gtest/gtest.h>
#include <glm/geometric.hpp>

#include "retarget/ik/joint_limits.h"
#include "tests/retarget/ik_test_support.h"

namespace crowd::retarget {
namespace {

using test::Random;
using test::Similarity;
using test::TestChain;

struct Problem {
  TestChain chain;
  glm::vec3 target{0.0f};
  TwoBoneOptions options;
};

struct Solved {
  std::vector<glm::vec3> positions;
  IkResult result;
};

Solved solve(const Problem& problem) {
  std::vector<glm::vec3> positions = problem.chain.rest_pose();
  const IkResult result = solve_two_bone(problem.chain.view(), positions, problem.target, problem.options);
  return {positions, result};
}

// The paper's arm: shoulder at the origin, both bones along +X at rest, the pole −Y; with
// `hinged`, arm2's elbow hinge (about +Z, 0 … 170°, so the elbow sits below the line).
Problem arm(glm::vec3 target, glm::vec3 pole = glm::vec3(0, -1, 0), bool hinged = false) {
  Problem p;
  p.chain.lengths = {0.3f, 0.25f};
  p.chain.rest_directions = {glm::vec3(1, 0, 0), glm::vec3(1, 0, 0)};
  if (hinged) {
    JointLimit hinge;
    hinge.kind = LimitKind::Hinge;
    hinge.axis = glm::vec3(0, 0, 1);
    hinge.min_angle = 0.0f;
    hinge.max_angle = 170.0f * test::kPi / 180.0f;
    p.chain.limits = {JointLimit{}, hinge};
  }
  p.target = target;
  p.options.pole = pole;
  return p;
}

// A random chain (random rest directions and lengths, a random pole), with a random hinge on the
// mid joint when `hinged`, and a target at `fraction` of the way from its least to its largest
// reach (random when negative), in a random direction.
Problem random_problem(Random& random, bool hinged, float fraction = -1.0f) {
  Problem p;
  p.chain = test::random_chain(random, 2);
  p.chain.root_frame = random.rotation();
  p.options.pole = random.direction() * random.in(0.1f, 3.0f);
  if (hinged) {
    JointLimit hinge;
    hinge.kind = LimitKind::Hinge;
    const glm::vec3 rest = p.chain.rest_directions[1];
    hinge.axis = rotate_about(any_perpendicular(rest), rest, random.in(0.0f, 2.0f * test::kPi));
    hinge.min_angle = random.in(-2.5f, 0.5f);
    hinge.max_angle = random.in(hinge.min_angle + 0.3f, 3.0f);
    p.chain.limits = {JointLimit{}, hinge};
  }
  const ReachLimits reach = two_bone_reach(p.chain.view(), p.options.pole);
  const float f = fraction >= 0.0f ? fraction : random.unit();
  p.target = test::point_at(random, p.chain.root, reach.min_reach + (reach.max_reach - reach.min_reach) * f);
  return p;
}

// Finite, the root kept, both bones their length, no iterations.
void expect_valid(const Problem& p, const Solved& s, float tolerance) {
  ASSERT_TRUE(test::all_finite(s.positions));
  EXPECT_EQ(s.positions[0], p.chain.root);
  EXPECT_NEAR(glm::distance(s.positions[0], s.positions[1]), p.chain.lengths[0], tolerance);
  EXPECT_NEAR(glm::distance(s.positions[1], s.positions[2]), p.chain.lengths[1], tolerance);
  EXPECT_TRUE(std::isfinite(s.result.error));
  EXPECT_EQ(s.result.iterations, 0);
}

// The mid joint's hinge holds in the solved pose, measured as ik_chain.h defines the frames: the
// forearm, seen from the upper bone's shortest-arc frame, lies in the hinge plane within the range.
void expect_hinge_honoured(const Problem& p, const Solved& s, float slack) {
  const IkChain chain = p.chain.view();
  std::array<glm::quat, 3> local{}, global{};
  chain_rotations(chain, s.positions, local, global);
  const JointLimit& hinge = p.chain.limits[1];
  // Where the upper bone points nearly against its rest direction its shortest-arc frame is
  // ill-conditioned (ik_two_bone.h): rounding there moves the measured frame, not the pose.
  const glm::vec3 upper = glm::normalize(s.positions[1] - s.positions[0]);
  if (glm::dot(glm::conjugate(chain.root_frame) * upper, chain.rest_directions[0]) < -0.99f) return;
  const glm::vec3 forearm = glm::conjugate(global[0]) * glm::normalize(s.positions[2] - s.positions[1]);
  EXPECT_LE(hinge_plane_deviation(hinge.axis, forearm), slack);
  const float angle = hinge_angle(hinge.axis, chain.rest_directions[1], forearm);
  EXPECT_GE(angle, hinge.min_angle - slack);
  EXPECT_LE(angle, hinge.max_angle + slack);
}

TEST(TwoBoneIk, SolvesTheArmByTheLawOfCosines) {
  for (const bool hinged : {false, true}) {
    const Problem p = arm(glm::vec3(0.4f, 0, 0), glm::vec3(0, -1, 0), hinged);
    const Solved s = solve(p);
    EXPECT_EQ(s.result.status, IkStatus::Reached);
    EXPECT_EQ(s.result.error, 0.0f);
    EXPECT_EQ(s.positions[2], p.target);
    // Along: (l1² - l2² + d²) / 2d = 0.234375; off: sqrt(l1² - along²), toward the pole (-Y).
    EXPECT_NEAR(s.positions[1].x, 0.234375f, 1e-6f);
    EXPECT_NEAR(s.positions[1].y, -std::sqrt(0.09f - 0.234375f * 0.234375f), 1e-6f);
    EXPECT_NEAR(s.positions[1].z, 0.0f, 1e-7f);
  }
  // Without a hinge the other pole bends the other way; arm2's hinge bends one way only.
  EXPECT_NEAR(solve(arm(glm::vec3(0.4f, 0, 0), glm::vec3(0, 1, 0))).positions[1].y,
              std::sqrt(0.09f - 0.234375f * 0.234375f), 1e-6f);
  EXPECT_LT(solve(arm(glm::vec3(0.4f, 0, 0), glm::vec3(0, 1, 0), true)).positions[1].y, 0.0f);
}

TEST(TwoBoneIk, ReachesEveryReachableTargetExactly) {
  Random random(1);
  for (const bool hinged : {false, true}) {
    for (int i = 0; i < 3000; ++i) {
      const Problem p = random_problem(random, hinged);
      const Solved s = solve(p);
      const float chain = p.chain.total_length();
      SCOPED_TRACE(i);
      expect_valid(p, s, 1e-5f * chain);
      EXPECT_NE(s.result.status, IkStatus::OutOfReach);
      EXPECT_LE(glm::distance(s.positions[2], p.target), 2e-5f * chain);
      EXPECT_LE(s.result.error, 2e-5f * chain);
      if (hinged) expect_hinge_honoured(p, s, 1e-4f);
    }
  }
}

TEST(TwoBoneIk, WithoutLimitsTheReachIsTheLengthShell) {
  Random random(7);
  for (int i = 0; i < 200; ++i) {
    const Problem p = random_problem(random, false);
    const ReachLimits reach = two_bone_reach(p.chain.view(), p.options.pole, p.chain.root);
    EXPECT_NEAR(reach.max_reach, p.chain.lengths[0] + p.chain.lengths[1], 1e-6f);
    EXPECT_NEAR(reach.min_reach, std::fabs(p.chain.lengths[0] - p.chain.lengths[1]), 1e-5f);
    EXPECT_EQ(reach.root, p.chain.root);
  }
  // arm2's hinge stops 10° short of folding flat: the least distance is the law of cosines at 170°.
  const ReachLimits reach = two_bone_reach(arm(glm::vec3(0), glm::vec3(0, -1, 0), true).chain.view(), glm::vec3(0, -1, 0));
  EXPECT_NEAR(reach.min_reach, std::sqrt(0.09f + 0.0625f + 2.0f * 0.3f * 0.25f * std::cos(170.0f * test::kPi / 180.0f)),
              1e-6f);
  EXPECT_NEAR(reach.max_reach, 0.55f, 1e-6f);
}

TEST(TwoBoneIk, HingedChainsReachEveryDistanceTheirRangeAllowsAndNoOther) {
  Random random(2);
  // The ends of the range exactly, beyond its far end, and inside its near end.
  for (const float fraction : {0.0f, 1.0f, 1.3f, -0.5f}) {
    for (int i = 0; i < 500; ++i) {
      Problem p = random_problem(random, true, std::max(fraction, 0.0f));
      const ReachLimits reach = two_bone_reach(p.chain.view(), p.options.pole, p.chain.root);
      if (fraction < 0.0f) p.target = p.chain.root + glm::normalize(p.target - p.chain.root) * (0.5f * reach.min_reach);
      const Solved s = solve(p);
      const float chain = p.chain.total_length();
      SCOPED_TRACE(i);
      expect_valid(p, s, 2e-5f * chain);
      expect_hinge_honoured(p, s, 1e-4f);
      const float reached = glm::distance(s.positions[2], p.chain.root);
      EXPECT_GE(reached, reach.min_reach - 2e-5f * chain);
      EXPECT_LE(reached, reach.max_reach + 2e-5f * chain);
      if (fraction == 0.0f || fraction == 1.0f) EXPECT_LE(s.result.error, 2e-5f * chain);
      else EXPECT_NE(s.result.status, IkStatus::Reached);
    }
  }
}

// The elbow as a function of the target is continuous along a path: consecutive solves along
// finely spaced targets move it by a bounded multiple of the step (a flip would jump by up to
// twice the upper bone).
void expect_continuous_along(const Problem& base, glm::vec3 from, glm::vec3 to, int steps) {
  Problem p = base;
  p.target = from;
  glm::vec3 previous = solve(p).positions[1];
  const float step = glm::distance(from, to) / static_cast<float>(steps);
  for (int i = 1; i <= steps; ++i) {
    p.target = from + (to - from) * (static_cast<float>(i) / static_cast<float>(steps));
    const Solved s = solve(p);
    EXPECT_EQ(s.result.status, IkStatus::Reached) << i;
    EXPECT_LE(glm::distance(s.positions[1], previous), 20.0f * step) << "step " << i << " at " << p.target.x << ", "
                                                                    << p.target.y << ", " << p.target.z;
    previous = s.positions[1];
  }
}

TEST(TwoBoneIk, TheElbowNeverFlipsAcrossThePoleLineOrTheShoulder) {
  // arm2 (pole −Y, the rest pointing +X): straight lines of targets that pass under the shoulder
  // (across the pole's line), and in front of it from its right to its left and back over it.
  for (const bool hinged : {false, true}) {
    const Problem p = arm(glm::vec3(0), glm::vec3(0, -1, 0), hinged);
    SCOPED_TRACE(hinged ? "hinged" : "unlimited");
    expect_continuous_along(p, glm::vec3(0.3f, -0.35f, 0.05f), glm::vec3(-0.3f, -0.35f, 0.05f), 600);
    expect_continuous_along(p, glm::vec3(0.2f, -0.4f, -0.2f), glm::vec3(-0.2f, -0.4f, 0.25f), 600);
    expect_continuous_along(p, glm::vec3(0.35f, 0.05f, 0.3f), glm::vec3(-0.35f, 0.05f, 0.3f), 600);
    expect_continuous_along(p, glm::vec3(0.1f, -0.45f, 0.1f), glm::vec3(0.1f, 0.45f, 0.1f), 600);
    // Directly under the shoulder, on the pole's line, the arm is the one that reaches (0.4, 0, 0)
    // turned by −90° about +Z: the bend the shoulder's swing carries down, not a side picked
    // by the pole (a pole solve has none there).
    Problem down = p;
    down.target = glm::vec3(0, -0.4f, 0);
    const Solved s = solve(down);
    EXPECT_EQ(s.result.status, IkStatus::Reached);
    EXPECT_NEAR(glm::distance(s.positions[1], glm::vec3(-std::sqrt(0.09f - 0.234375f * 0.234375f), -0.234375f, 0.0f)),
                0.0f, 1e-6f);
  }
}

TEST(TwoBoneIk, UnreachableTargetsGetTheNearestDistanceAlongTheirDirection) {
  const Problem far = arm(glm::vec3(0, 2, 0));
  Solved s = solve(far);
  EXPECT_EQ(s.result.status, IkStatus::OutOfReach);
  EXPECT_NEAR(s.result.error, 2.0f - 0.55f, 1e-6f);
  EXPECT_NEAR(glm::distance(s.positions[1], glm::vec3(0, 0.3f, 0)), 0.0f, 1e-6f);
  EXPECT_NEAR(glm::distance(s.positions[2], glm::vec3(0, 0.55f, 0)), 0.0f, 1e-6f);
  // Inside the least reach (0.05 without a hinge): pushed out along the target's direction.
  const Problem near = arm(glm::vec3(0.02f, 0.01f, 0));
  s = solve(near);
  expect_valid(near, s, 1e-6f);
  EXPECT_EQ(s.result.status, IkStatus::OutOfReach);
  EXPECT_NEAR(glm::distance(s.positions[2], glm::normalize(near.target) * 0.05f), 0.0f, 1e-6f);
  // arm2's hinge holds it further out (its least reach is 0.0745), where the lengths alone would
  // not: Limited, not out of reach.
  const Problem held = arm(glm::vec3(0.06f, 0.0f, 0.02f), glm::vec3(0, -1, 0), true);
  s = solve(held);
  EXPECT_EQ(s.result.status, IkStatus::Limited);
  EXPECT_NEAR(glm::length(s.positions[2]), two_bone_reach(held.chain.view(), held.options.pole).min_reach, 1e-6f);
  expect_hinge_honoured(held, s, 1e-5f);
}

TEST(TwoBoneIk, TargetOnTheRoot) {
  // Equal bones fold flat onto the root, in the rest plane, the mid joint along the rest.
  Problem p = arm(glm::vec3(0.0f), glm::vec3(0, 0, 1));
  p.chain.lengths = {0.3f, 0.3f};
  Solved s = solve(p);
  expect_valid(p, s, 1e-6f);
  EXPECT_EQ(s.result.status, IkStatus::Reached);
  EXPECT_NEAR(glm::length(s.positions[2]), 0.0f, 1e-6f);
  EXPECT_NEAR(glm::distance(s.positions[1], glm::vec3(0.3f, 0, 0)), 0.0f, 1e-6f);
  // Unequal bones: out of reach, at the least reach along the rest effector's direction.
  s = solve(arm(glm::vec3(0.0f)));
  EXPECT_EQ(s.result.status, IkStatus::OutOfReach);
  EXPECT_NEAR(glm::length(s.positions[2]), 0.05f, 1e-6f);
  EXPECT_NEAR(s.result.error, 0.05f, 1e-6f);
}

TEST(TwoBoneIk, APoleAlongTheRestAndZeroLengthBonesStillSolve) {
  Problem p = arm(glm::vec3(0.4f, 0.1f, 0), glm::vec3(1, 0, 0));  // the pole along r0
  Solved s = solve(p);
  expect_valid(p, s, 1e-6f);
  EXPECT_EQ(s.result.status, IkStatus::Reached);
  EXPECT_TRUE(test::same_bits(solve(p).positions, s.positions));
  p = arm(glm::vec3(0, 0.25f, 0));
  p.chain.lengths = {0.0f, 0.25f};
  s = solve(p);
  expect_valid(p, s, 1e-6f);
  EXPECT_EQ(s.result.status, IkStatus::Reached);
  EXPECT_EQ(s.positions[1], glm::vec3(0.0f));
  p.chain.lengths = {0.3f, 0.0f};
  p.target = glm::vec3(0, 0, 1);
  s = solve(p);
  expect_valid(p, s, 1e-6f);
  EXPECT_EQ(s.result.status, IkStatus::OutOfReach);
  EXPECT_NEAR(glm::distance(s.positions[2], glm::vec3(0, 0, 0.3f)), 0.0f, 1e-6f);
  p.chain.lengths = {0.0f, 0.0f};
  s = solve(p);
  expect_valid(p, s, 0.0f);
  EXPECT_EQ(s.positions[2], glm::vec3(0.0f));
  EXPECT_EQ(s.result.status, IkStatus::OutOfReach);
  p.target = glm::vec3(0.0f);
  EXPECT_EQ(solve(p).result.status, IkStatus::Reached);
}

TEST(TwoBoneIk, SofteningApproachesFullExtensionSmoothly) {
  const float reach = 0.55f;
  const float soften = 0.2f;
  const float soft_start = reach * (1.0f - soften);
  float previous = 0.05f;  // the least reach, where targets nearer are pushed out to
  for (int i = 1; i <= 400; ++i) {
    const float d = 2.0f * reach * static_cast<float>(i) / 400.0f;
    Problem p = arm(glm::vec3(d, 0, 0));
    p.options.soften = soften;
    const Solved s = solve(p);
    expect_valid(p, s, 1e-6f);
    const float solved = glm::length(s.positions[2]);
    if (d <= soft_start && d >= 0.05f) {
      EXPECT_EQ(s.result.status, IkStatus::Reached) << d;
      EXPECT_NEAR(solved, d, 1e-6f);
    }
    if (d > soft_start) {
      EXPECT_LT(solved, reach) << d;  // never snaps straight
      EXPECT_LT(solved, d);
      EXPECT_EQ(s.result.status, d <= reach ? IkStatus::Limited : IkStatus::OutOfReach) << d;
    }
    EXPECT_GE(solved, previous - 1e-6f);                          // monotonic
    EXPECT_LE(solved - previous, 2.0f * reach / 400.0f + 1e-6f);  // slope at most 1: no snap
    previous = solved;
  }
  EXPECT_GT(previous, reach - 0.01f);  // and gets close to straight far away
}

TEST(TwoBoneIk, CommutesWithTranslatedRotatedScaledAndMirroredParents) {
  Random random(3);
  for (const Similarity& t : test::parent_transforms()) {
    for (int i = 0; i < 300; ++i) {
      Problem p = random_problem(random, i % 2 == 0, i % 10 == 0 ? 1.3f : -1.0f);  // some out of reach
      p.options.soften = i % 3 == 0 ? 0.1f : 0.0f;
      Problem q = p;
      q.chain = t.chain(p.chain);
      q.target = t.point(p.target);
      q.options.pole = t.direction(p.options.pole);
      const Solved original = solve(p);
      const Solved moved = solve(q);
      EXPECT_EQ(moved.result.status, original.result.status);
      const float tolerance = 2e-5f * p.chain.total_length() * t.scale + 1e-6f * glm::length(t.translation);
      EXPECT_NEAR(moved.result.error, original.result.error * t.scale, tolerance);
      for (int k = 0; k < 3; ++k)
        EXPECT_LE(glm::distance(moved.positions[k], t.point(original.positions[k])), tolerance) << i << " " << k;
    }
  }
}

TEST(TwoBoneIk, IsDeterministicAndNeverNaN) {
  Random random(4);
  for (int i = 0; i < 200; ++i) {
    const Problem p = random_problem(random, i % 2 == 0);
    EXPECT_TRUE(test::same_bits(solve(p).positions, solve(p).positions));
  }
  // Degenerate everything at once.
  Problem p = arm(glm::vec3(0.0f), glm::vec3(0.0f));
  p.chain.lengths = {0.3f, 0.3f};
  Solved s = solve(p);
  expect_valid(p, s, 1e-6f);
  p.chain.lengths = {-1.0f, 1e15f};
  p.target = glm::vec3(1e15f);
  p.options.soften = 7.0f;
  s = solve(p);
  ASSERT_TRUE(test::all_finite(s.positions));
  EXPECT_TRUE(std::isfinite(s.result.error));
}

TEST(TwoBoneIk, TakesOnlyChainsWhoseLimitsItHonours) {
  Problem p = arm(glm::vec3(0.4f, 0, 0), glm::vec3(0, -1, 0), true);
  EXPECT_TRUE(solves_two_bone(p.chain.view()));
  p.chain.limits[0].kind = LimitKind::Cone;  // a shoulder cone: FABRIK's
  p.chain.limits[0].max_angle = 1.0f;
  EXPECT_FALSE(solves_two_bone(p.chain.view()));
  EXPECT_THROW((void)solve(p), std::invalid_argument);
  p.chain.limits[0].kind = LimitKind::None;
  p.chain.limits[1].kind = LimitKind::Cone;
  EXPECT_FALSE(solves_two_bone(p.chain.view()));
  Random random(1);
  EXPECT_FALSE(solves_two_bone(test::random_chain(random, 3).view()));
  std::vector<glm::vec3> two(2);
  EXPECT_THROW((void)solve_two_bone(arm(glm::vec3(0)).chain.view(), two, glm::vec3(0), {}), std::invalid_argument);
}

}  // namespace
}  // namespace crowd::retarget
