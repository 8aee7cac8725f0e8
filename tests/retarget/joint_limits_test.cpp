#include "retarget/ik/joint_limits.h"

#include <cmath>

#include <gtest/gtest.h>
#include <glm/geometric.hpp>

#include "retarget/ik/direction_math.h"
#include "tests/retarget/ik_test_support.h"

namespace crowd::retarget {
namespace {

using test::kPi;
using test::Random;

constexpr float kDeg = kPi / 180.0f;

JointLimit hinge(glm::vec3 axis, float min_deg, float max_deg) {
  return JointLimit{LimitKind::Hinge, axis, min_deg * kDeg, max_deg * kDeg};
}
JointLimit cone(glm::vec3 axis, float max_deg) {
  return JointLimit{LimitKind::Cone, axis, 0.0f, max_deg * kDeg};
}

void expect_direction_near(glm::vec3 actual, glm::vec3 expected, float tolerance = 1e-6f) {
  EXPECT_NEAR(actual.x, expected.x, tolerance);
  EXPECT_NEAR(actual.y, expected.y, tolerance);
  EXPECT_NEAR(actual.z, expected.z, tolerance);
}

using test::kX;
using test::kY;
using test::kZ;

TEST(DirectionMath, MinimalRotationTakesFromToToEvenWhenNearlyOpposite) {
  Random random(11);
  for (int i = 0; i < 2000; ++i) {
    const glm::vec3 from = random.direction();
    // Every fourth case within a hair of the opposite direction, where the half-way formula fails.
    const glm::vec3 to = i % 4 == 0 ? glm::normalize(-from + random.direction() * 1e-4f) : random.direction();
    const glm::quat q = minimal_rotation(from, to);
    EXPECT_NEAR(glm::length(q), 1.0f, 1e-6f);
    expect_direction_near(q * from, to, 2e-6f);
    // Shortest arc: the axis is perpendicular to both.
    const glm::vec3 axis(q.x, q.y, q.z);
    EXPECT_NEAR(glm::dot(axis, from), 0.0f, 1e-6f);
  }
  EXPECT_EQ(minimal_rotation(kY, kY), glm::quat(1, 0, 0, 0));
  const glm::quat flip = minimal_rotation(kY, -kY);
  expect_direction_near(flip * kY, -kY);
}

TEST(DirectionMath, DegenerateInputsHaveFallbacks) {
  EXPECT_EQ(safe_normalize(glm::vec3(0.0f), kZ), kZ);
  EXPECT_EQ(safe_normalize(glm::vec3(0, 3, 0), kZ), kY);
  EXPECT_EQ(any_perpendicular(glm::vec3(0.0f)), kX);
  Random random(3);
  for (int i = 0; i < 200; ++i) {
    const glm::vec3 v = random.direction() * random.in(1e-6f, 10.0f);
    const glm::vec3 p = any_perpendicular(v);
    EXPECT_NEAR(glm::length(p), 1.0f, 1e-6f);
    EXPECT_NEAR(glm::dot(p, v) / glm::length(v), 0.0f, 1e-6f);
  }
  EXPECT_EQ(angle_between(glm::vec3(0.0f), kX), 0.0f);
  EXPECT_NEAR(angle_between(kX, -kX), kPi, 1e-6f);
  expect_direction_near(rotate_about(kX, kZ, kPi / 2), kY);
}

TEST(HingeLimit, KeepsAnAllowedDirectionAndReportsNoActivity) {
  const JointLimit elbow = hinge(kZ, 0.0f, 150.0f);
  const glm::vec3 bent = rotate_about(kX, kZ, 60.0f * kDeg);
  const LimitedDirection result = apply_joint_limit(elbow, kX, bent);
  expect_direction_near(result.direction, bent);
  EXPECT_FALSE(result.active);
  EXPECT_NEAR(hinge_angle(kZ, kX, bent), 60.0f * kDeg, 1e-6f);
}

TEST(HingeLimit, ProjectsIntoThePlaneAndClampsToTheNearerEnd) {
  const JointLimit elbow = hinge(kZ, 0.0f, 150.0f);
  // Out of the plane, angle inside the range: projected.
  LimitedDirection result = apply_joint_limit(elbow, kX, glm::normalize(glm::vec3(1, 1, 1)));
  expect_direction_near(result.direction, glm::normalize(glm::vec3(1, 1, 0)));
  EXPECT_TRUE(result.active);
  // Past the top end (160°): to 150°.
  result = apply_joint_limit(elbow, kX, rotate_about(kX, kZ, 160.0f * kDeg));
  EXPECT_NEAR(hinge_angle(kZ, kX, result.direction), 150.0f * kDeg, 1e-6f);
  EXPECT_TRUE(result.active);
  // At -10°: nearer to 0° than to 150° (which is 200° away around the circle).
  result = apply_joint_limit(elbow, kX, rotate_about(kX, kZ, -10.0f * kDeg));
  expect_direction_near(result.direction, kX);
  // At -170° (= 190°): 40° from 150° around the back, 170° from 0°: to 150°.
  result = apply_joint_limit(elbow, kX, rotate_about(kX, kZ, -170.0f * kDeg));
  EXPECT_NEAR(hinge_angle(kZ, kX, result.direction), 150.0f * kDeg, 1e-5f);
  // Straight along the axis every plane direction is as near: the one nearest rest.
  result = apply_joint_limit(hinge(kZ, 20.0f, 90.0f), kX, kZ);
  EXPECT_NEAR(hinge_angle(kZ, kX, result.direction), 20.0f * kDeg, 1e-6f);
}

TEST(HingeLimit, ObliqueOrUnnormalisedAxesStillGiveUnitDirections) {
  Random random(5);
  for (int i = 0; i < 500; ++i) {
    const JointLimit limit =
        hinge(random.direction() * random.in(0.5f, 2.0f), random.in(-180, 0), random.in(0, 180));
    const LimitedDirection result = apply_joint_limit(limit, random.direction(), random.direction());
    EXPECT_NEAR(glm::length(result.direction), 1.0f, 1e-5f);
  }
}

TEST(ConeLimit, ClampsOntoTheConeAlongTheGreatCircle) {
  const JointLimit swing = cone(kY, 35.0f);
  const glm::vec3 inside = rotate_about(kY, kX, 30.0f * kDeg);
  LimitedDirection result = apply_joint_limit(swing, kY, inside);
  EXPECT_EQ(result.direction, inside);
  EXPECT_FALSE(result.active);
  const glm::vec3 outside = rotate_about(kY, kX, 80.0f * kDeg);
  result = apply_joint_limit(swing, kY, outside);
  expect_direction_near(result.direction, rotate_about(kY, kX, 35.0f * kDeg));
  EXPECT_TRUE(result.active);
  // Exactly opposite the axis: toward the rest direction's side, here any perpendicular (rest
  // is the axis); the result is on the cone either way.
  result = apply_joint_limit(swing, kY, -kY);
  EXPECT_NEAR(angle_between(result.direction, kY), 35.0f * kDeg, 1e-6f);
  result = apply_joint_limit(cone(kY, 10.0f), kX, -kY);
  expect_direction_near(result.direction, rotate_about(kY, -kZ, 10.0f * kDeg));
}

// Seeded property: whatever comes in, the result is unit, allowed, no farther from the input
// than the input is from any allowed direction we sample, and clamping is idempotent.
TEST(JointLimits, ResultIsAllowedNearestAndIdempotent) {
  Random random(2024);
  for (int i = 0; i < 1000; ++i) {
    const glm::vec3 rest = random.direction();
    const bool is_hinge = i % 2 == 0;
    JointLimit limit;
    if (is_hinge) {
      const glm::vec3 axis = glm::normalize(glm::cross(rest, random.direction()));
      const float a = random.in(-180.0f, 180.0f), b = random.in(-180.0f, 180.0f);
      limit = hinge(axis, std::min(a, b), std::max(a, b));
    } else {
      limit = cone(random.direction(), random.in(0.0f, 180.0f));
    }
    const glm::vec3 direction = random.direction();
    const LimitedDirection result = apply_joint_limit(limit, rest, direction);
    ASSERT_NEAR(glm::length(result.direction), 1.0f, 1e-5f);
    if (is_hinge) {
      EXPECT_LE(hinge_plane_deviation(limit.axis, result.direction), 1e-5f);
      const float angle = hinge_angle(limit.axis, rest, result.direction);
      EXPECT_GE(angle, limit.min_angle - 1e-5f);
      EXPECT_LE(angle, limit.max_angle + 1e-5f);
    } else {
      EXPECT_LE(angle_between(result.direction, limit.axis), limit.max_angle + 1e-5f);
    }
    const LimitedDirection again = apply_joint_limit(limit, rest, result.direction);
    EXPECT_FALSE(again.active) << i;
    EXPECT_LE(angle_between(again.direction, result.direction), 1e-5f);
    // Nearest: no sampled allowed direction is closer to the input.
    const float achieved = angle_between(direction, result.direction);
    for (int s = 0; s < 20; ++s) {
      const glm::vec3 allowed = apply_joint_limit(limit, rest, random.direction()).direction;
      EXPECT_GE(angle_between(direction, allowed), achieved - 1e-5f);
    }
  }
}

TEST(JointLimits, NoneIsFree) {
  const LimitedDirection result = apply_joint_limit(JointLimit{}, kY, kX);
  EXPECT_EQ(result.direction, kX);
  EXPECT_FALSE(result.active);
}

}  // namespace
}  // namespace crowd::retarget
