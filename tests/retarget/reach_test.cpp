#include "retarget/method/reach.h"

#include <cmath>
#include <cstdint>
#include <limits>
#include <random>
#include <utility>
#include <vector>

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#include "retarget/scene/input_error.h"
#include "tests/retarget/random_geometry.h"

namespace crowd::retarget {
namespace {

using test::uniform;
using test::expect_near;

glm::vec3 random_direction(std::mt19937& rng) {
  for (;;) {
    const glm::vec3 v(uniform(rng, -1, 1), uniform(rng, -1, 1), uniform(rng, -1, 1));
    const float length = glm::length(v);
    if (length > 0.1f && length <= 1.0f) return v / length;
  }
}

TEST(ReachTest, ShellBoundsOfAChain) {
  const ReachLimits arm = chain_reach(std::vector<float>{0.3f, 0.25f});
  EXPECT_FLOAT_EQ(arm.max_reach, 0.55f);
  EXPECT_NEAR(arm.min_reach, 0.05f, 1e-7f);
  const ReachLimits long_first = chain_reach(std::vector<float>{0.5f, 0.1f, 0.1f});
  EXPECT_FLOAT_EQ(long_first.max_reach, 0.7f);
  EXPECT_NEAR(long_first.min_reach, 0.3f, 1e-7f);
  const ReachLimits equal = chain_reach(std::vector<float>{0.3f, 0.3f});
  EXPECT_EQ(equal.min_reach, 0.0f);
  const ReachLimits single = chain_reach(std::vector<float>{0.4f}, glm::vec3(1, 2, 3));
  EXPECT_FLOAT_EQ(single.min_reach, 0.4f);
  EXPECT_FLOAT_EQ(single.max_reach, 0.4f);
  EXPECT_EQ(single.root, glm::vec3(1, 2, 3));
  const ReachLimits folded = chain_reach(std::vector<float>{0.0f, 0.0f});
  EXPECT_EQ(folded.min_reach, 0.0f);
  EXPECT_EQ(folded.max_reach, 0.0f);
}

TEST(ReachTest, RejectsBadChains) {
  EXPECT_THROW(chain_reach(std::vector<float>{}), InputError);
  EXPECT_THROW(chain_reach(std::vector<float>{0.2f, -0.1f}), InputError);
  EXPECT_THROW(chain_reach(std::vector<float>{std::numeric_limits<float>::infinity()}), InputError);
  EXPECT_THROW(chain_reach(std::vector<float>{0.2f}, glm::vec3(std::numeric_limits<float>::quiet_NaN())),
               InputError);
}

TEST(ReachTest, BeyondMaximumLandsOnTheMaximumSphereAlongTheRay) {
  ReachLimits limits = chain_reach(std::vector<float>{0.3f, 0.25f}, glm::vec3(0.5f, 1.0f, -0.2f));
  glm::vec3 p = limits.root + glm::vec3(0.6f, 0.8f, 0.0f);  // distance 1
  EXPECT_TRUE(clamp_to_reach(p, limits));
  expect_near(p, limits.root + 0.55f * glm::vec3(0.6f, 0.8f, 0.0f), 1e-6f);
}

TEST(ReachTest, InsideMinimumLandsOnTheMinimumSphereAlongTheRay) {
  ReachLimits limits = chain_reach(std::vector<float>{0.5f, 0.1f, 0.1f});
  glm::vec3 p(0.0f, 0.0f, 0.1f);
  EXPECT_TRUE(clamp_to_reach(p, limits));
  expect_near(p, {0.0f, 0.0f, 0.3f}, 1e-6f);
}

TEST(ReachTest, ReachablePointsStayPut) {
  ReachLimits limits = chain_reach(std::vector<float>{0.3f, 0.25f});
  for (const glm::vec3& inside : {glm::vec3(0.2f, 0.0f, 0.0f), glm::vec3(0.0f, -0.55f, 0.0f), glm::vec3(0.05f, 0, 0)}) {
    glm::vec3 p = inside;
    EXPECT_FALSE(clamp_to_reach(p, limits));
    EXPECT_EQ(p, inside);
  }
}

TEST(ReachTest, PointAtTheRootGoesAlongTheFallbackDirection) {
  ReachLimits limits = chain_reach(std::vector<float>{0.5f, 0.1f}, glm::vec3(1, 1, 1));
  glm::vec3 p = limits.root;
  EXPECT_TRUE(clamp_to_reach(p, limits));
  expect_near(p, glm::vec3(1.0f, 1.0f - 0.4f, 1.0f), 1e-6f);
  limits.fallback_direction = {1, 0, 0};
  p = limits.root;
  EXPECT_TRUE(clamp_to_reach(p, limits));
  expect_near(p, glm::vec3(1.4f, 1.0f, 1.0f), 1e-6f);
  // With no minimum the root is reachable.
  const ReachLimits open = chain_reach(std::vector<float>{0.3f, 0.3f});
  glm::vec3 q(0.0f);
  EXPECT_FALSE(clamp_to_reach(q, open));
  EXPECT_EQ(q, glm::vec3(0.0f));
}

TEST(ReachTest, ZeroLengthChainPullsEverythingToTheRoot) {
  const ReachLimits limits = chain_reach(std::vector<float>{0.0f}, glm::vec3(2, 0, 0));
  glm::vec3 p(3, 4, 5);
  EXPECT_TRUE(clamp_to_reach(p, limits));
  EXPECT_EQ(p, glm::vec3(2, 0, 0));
}

TEST(ReachTest, FractionCountsMovedPointsAndClampingIsIdempotent) {
  const ReachLimits limits = chain_reach(std::vector<float>{0.3f, 0.25f});
  std::vector<glm::vec3> points{{0.2f, 0, 0}, {1.0f, 0, 0}, {0, 0.01f, 0}, {0, 0.3f, 0}, {0, 0, -2.0f},
                                {0.1f, 0.1f, 0}, {0.3f, 0, 0}, {0, 0.4f, 0}, {0, 0, 0.5f}, {0.2f, 0.2f, 0}};
  EXPECT_FLOAT_EQ(clamp_to_reach(points, limits), 0.3f);
  EXPECT_EQ(clamp_to_reach(points, limits), 0.0f);
  std::vector<glm::vec3> none;
  EXPECT_EQ(clamp_to_reach(none, limits), 0.0f);
}

TEST(ReachTest, SeededChainsAndTargetsEndInsideTheShell) {
  std::mt19937 rng(11);
  for (int trial = 0; trial < 200; ++trial) {
    std::vector<float> bones(1 + rng() % 5);
    for (float& bone : bones) bone = uniform(rng, 0.0f, 0.5f);
    bones[0] += 0.01f;
    const glm::vec3 root(uniform(rng, -1, 1), uniform(rng, -1, 1), uniform(rng, -1, 1));
    const ReachLimits limits = chain_reach(bones, root);
    ASSERT_LE(limits.min_reach, limits.max_reach);
    const float distance = uniform(rng, 0.0f, 2.0f * limits.max_reach + 0.1f);
    const glm::vec3 direction = random_direction(rng);
    glm::vec3 p = root + distance * direction;
    const float before = glm::length(p - root);
    const bool outside = before > limits.max_reach * (1 + kReachTolerance) ||
                         before < limits.min_reach * (1 - kReachTolerance);
    EXPECT_EQ(clamp_to_reach(p, limits), outside);
    const float after = glm::length(p - root);
    EXPECT_GE(after, limits.min_reach * (1 - 1e-5f) - 1e-6f);
    EXPECT_LE(after, limits.max_reach * (1 + 1e-5f) + 1e-6f);
    if (outside && after > 1e-4f) {
      EXPECT_GT(glm::dot(p - root, direction), 0.0f);
    }
  }
}

TEST(ReachTest, HugeAndTinyOffsetsStayFinite) {
  const ReachLimits limits = chain_reach(std::vector<float>{0.3f, 0.25f});
  glm::vec3 far(3e37f, -3e37f, 3e37f);
  EXPECT_TRUE(clamp_to_reach(far, limits));
  EXPECT_NEAR(glm::length(far), 0.55f, 1e-6f);
  glm::vec3 near_root(1e-40f, 0.0f, 0.0f);
  EXPECT_TRUE(clamp_to_reach(near_root, limits));
  expect_near(near_root, {0.05f, 0.0f, 0.0f}, 1e-7f);
}

// A band between 30° and 70° from +Y, 0.2 to 0.5 m from the root.
ReachLimits band() {
  ReachLimits limits;
  limits.min_reach = 0.2f;
  limits.max_reach = 0.5f;
  limits.axis = glm::vec3(0, 1, 0);
  limits.min_angle = 30.0f * 3.14159265f / 180.0f;
  limits.max_angle = 70.0f * 3.14159265f / 180.0f;
  return limits;
}

glm::vec3 at_polar(float degrees, float distance, float azimuth = 0.0f) {
  const float polar = degrees * 3.14159265f / 180.0f;
  return distance * glm::vec3(std::sin(polar) * std::cos(azimuth), std::cos(polar), std::sin(polar) * std::sin(azimuth));
}

TEST(ReachTest, ABandKeepsDirectionsBetweenItsAnglesAndTurnsOthersOntoItsNearerEdge) {
  const ReachLimits limits = band();
  for (const float azimuth : {0.0f, 1.3f, -2.5f}) {
    // Inside, and just inside the edges: untouched.
    for (const float degrees : {30.0f + 1e-3f, 50.0f, 70.0f - 1e-3f}) {
      glm::vec3 p = at_polar(degrees, 0.3f, azimuth);
      EXPECT_TRUE(within_reach(p, limits));
      EXPECT_FALSE(clamp_to_reach(p, limits));
    }
    // Nearer the axis than 30°: turned out to 30°, same azimuth and distance; beyond 70°: in to 70°.
    for (const auto& [from, to] : {std::pair{10.0f, 30.0f}, std::pair{29.9f, 30.0f}, std::pair{85.0f, 70.0f},
                                   std::pair{170.0f, 70.0f}}) {
      glm::vec3 p = at_polar(from, 0.3f, azimuth);
      EXPECT_FALSE(within_reach(p, limits)) << from;
      EXPECT_TRUE(clamp_to_reach(p, limits)) << from;
      expect_near(p, at_polar(to, 0.3f, azimuth), 1e-6f);
      EXPECT_TRUE(within_reach(p, limits));
      EXPECT_FALSE(clamp_to_reach(p, limits)) << "idempotent";
    }
  }
  // The distance and the angle together: onto the band's corner.
  glm::vec3 p = at_polar(5.0f, 2.0f, 0.7f);
  EXPECT_TRUE(clamp_to_reach(p, limits));
  expect_near(p, at_polar(30.0f, 0.5f, 0.7f), 1e-6f);
  // On the axis line the azimuth is the fallback direction's (straight down: x = 0).
  glm::vec3 up(0.0f, 0.3f, 0.0f);
  ReachLimits sideways = limits;
  sideways.fallback_direction = glm::vec3(0.6f, -0.8f, 0.0f);
  EXPECT_TRUE(clamp_to_reach(up, sideways));
  expect_near(up, at_polar(30.0f, 0.3f, 0.0f), 1e-6f);
}

TEST(ReachTest, ScaledReachScalesDistancesAndKeepsDirections) {
  const ReachLimits scaled = scaled_reach(band(), 2.5f);
  EXPECT_FLOAT_EQ(scaled.min_reach, 0.5f);
  EXPECT_FLOAT_EQ(scaled.max_reach, 1.25f);
  EXPECT_EQ(scaled.min_angle, band().min_angle);
  EXPECT_EQ(scaled.max_angle, band().max_angle);
  EXPECT_EQ(scaled.axis, band().axis);
  for (const float degrees : {0.0f, 45.0f, 100.0f})
    for (const float distance : {0.1f, 0.3f, 0.7f})
      EXPECT_EQ(within_reach(at_polar(degrees, distance), band()), within_reach(2.5f * at_polar(degrees, distance), scaled));
}

}  // namespace
}  // namespace crowd::retarget
