// The ring and random layouts of generate_crowd (retarget/scene/crowd.h), and how the scene reads them.
#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <glm/geometric.hpp>

#include "retarget/scene/crowd.h"
#include "retarget/method/crowd_motion.h"
#include "retarget/scene/input_error.h"
#include "retarget/scene/scene.h"

namespace crowd::retarget {
namespace {

using ::testing::AllOf;
using ::testing::HasSubstr;

constexpr float kPi = std::numbers::pi_v<float>;

CharactersSpec ring_of(int count, float radius, glm::vec3 center) {
  CharactersSpec spec;
  spec.count = count;
  spec.kinds.resize(1);
  spec.layout.kind = LayoutKind::Ring;
  spec.layout.radius = radius;
  spec.layout.center = center;
  return spec;
}

CharactersSpec random_of(int count, float width, float depth, float min_spacing, glm::vec3 center) {
  CharactersSpec spec;
  spec.count = count;
  spec.kinds.resize(1);
  spec.layout.kind = LayoutKind::Random;
  spec.layout.width = width;
  spec.layout.depth = depth;
  spec.layout.min_spacing = min_spacing;
  spec.layout.center = center;
  return spec;
}

// The way a character faces in the world: its +Z turned by its heading.
glm::vec3 forward(const Character& c) { return character_to_world(c, glm::vec3(0, 0, 1)) - c.position; }

TEST(RingLayout, CharactersStandOnTheCircleAtEvenAnglesFromPlusZ) {
  const glm::vec3 center(1.0f, 0.25f, -2.0f);
  const CharactersSpec spec = ring_of(12, 5.0f, center);
  const auto crowd = generate_crowd(spec, 3);
  ASSERT_EQ(crowd.size(), 12u);
  for (std::size_t i = 0; i < crowd.size(); ++i) {
    SCOPED_TRACE(i);
    const glm::vec3 offset = crowd[i].position - center;
    EXPECT_EQ(offset.y, 0.0f);
    EXPECT_NEAR(glm::length(offset), 5.0f, 1e-5f);
    const float angle = 2.0f * kPi * float(i) / 12.0f;
    EXPECT_NEAR(offset.x, 5.0f * std::sin(angle), 1e-5f);
    EXPECT_NEAR(offset.z, 5.0f * std::cos(angle), 1e-5f);
  }
  EXPECT_NEAR(crowd[0].position.z - center.z, 5.0f, 1e-6f);  // the first on +Z
  EXPECT_NEAR(crowd[3].position.x - center.x, 5.0f, 1e-5f);  // a quarter turn later on +X
}

TEST(RingLayout, RadiusZeroSpacesNeighboursBySpacingAlongTheArc) {
  CharactersSpec spec = ring_of(20, 0.0f, glm::vec3(0.0f));
  spec.layout.spacing = 1.5f;
  const auto crowd = generate_crowd(spec, 3);
  const float radius = 20.0f * 1.5f / (2.0f * kPi);
  for (const Character& c : crowd) EXPECT_NEAR(glm::length(c.position), radius, 1e-5f);
  // The chord between neighbours of an arc of 1.5 m.
  const float chord = 2.0f * radius * std::sin(kPi / 20.0f);
  for (std::size_t i = 0; i < crowd.size(); ++i)
    EXPECT_NEAR(glm::distance(crowd[i].position, crowd[(i + 1) % crowd.size()].position), chord, 1e-5f);
  EXPECT_NEAR(chord, 1.5f, 0.01f);
}

TEST(RingLayout, FaceCenterTurnsEveryoneTowardTheCentreThenAddsFacing) {
  const glm::vec3 center(-3.0f, 0.0f, 4.0f);
  CharactersSpec spec = ring_of(16, 6.0f, center);
  for (const Character& c : generate_crowd(spec, 9)) {
    const glm::vec3 inward = glm::normalize(center - c.position);
    EXPECT_GT(glm::dot(glm::normalize(forward(c)), inward), 0.99999f) << c.position.x << " " << c.position.z;
  }
  // Facing turns everyone by the same angle from there: a quarter turn about +Y.
  spec.facing = kPi / 2;
  const auto turned = generate_crowd(spec, 9);
  for (const Character& c : turned) {
    const glm::vec3 inward = glm::normalize(center - c.position);
    const glm::vec3 expected(inward.z, 0.0f, -inward.x);  // inward turned by +90° about +Y
    EXPECT_GT(glm::dot(glm::normalize(forward(c)), expected), 0.99999f);
  }
  // Without face_center everyone faces `facing`, as in a grid.
  spec.layout.face_center = false;
  for (const Character& c : generate_crowd(spec, 9)) EXPECT_EQ(c.yaw, kPi / 2);
}

TEST(RingLayout, JitterMovesRootsWithinHalfTheSpacingFraction) {
  CharactersSpec spec = ring_of(200, 10.0f, glm::vec3(0.0f));
  spec.layout.spacing = 2.0f;
  spec.layout.position_jitter = 0.5f;
  CharactersSpec still = spec;
  still.layout.position_jitter = 0.0f;
  const auto moved = generate_crowd(spec, 4);
  const auto ring = generate_crowd(still, 4);
  float largest = 0.0f;
  for (std::size_t i = 0; i < moved.size(); ++i) {
    const glm::vec3 offset = moved[i].position - ring[i].position;
    EXPECT_EQ(offset.y, 0.0f);
    largest = std::max({largest, std::abs(offset.x), std::abs(offset.z)});
    EXPECT_EQ(moved[i].yaw, ring[i].yaw);  // jitter moves, never turns
  }
  EXPECT_LE(largest, 0.5f * 2.0f / 2.0f + 1e-5f);
  EXPECT_GT(largest, 0.4f);
}

TEST(RandomLayout, RespectsMinSpacingForEveryPairAndStaysInsideTheRectangle) {
  const glm::vec3 center(2.0f, 0.5f, -3.0f);
  const CharactersSpec spec = random_of(120, 14.0f, 9.0f, 0.8f, center);
  const auto crowd = generate_crowd(spec, 21);
  ASSERT_EQ(crowd.size(), 120u);
  float closest = 1e9f;
  for (std::size_t i = 0; i < crowd.size(); ++i) {
    const glm::vec3 p = crowd[i].position;
    EXPECT_EQ(p.y, center.y);
    EXPECT_LE(std::abs(p.x - center.x), 7.0f) << i;
    EXPECT_LE(std::abs(p.z - center.z), 4.5f) << i;
    for (std::size_t j = i + 1; j < crowd.size(); ++j) closest = std::min(closest, glm::distance(p, crowd[j].position));
  }
  EXPECT_GE(closest, 0.8f);
  // It is a scatter across the whole rectangle, not a clump.
  float min_x = 1e9f, max_x = -1e9f, min_z = 1e9f, max_z = -1e9f;
  for (const Character& c : crowd) {
    min_x = std::min(min_x, c.position.x);
    max_x = std::max(max_x, c.position.x);
    min_z = std::min(min_z, c.position.z);
    max_z = std::max(max_z, c.position.z);
  }
  EXPECT_GT(max_x - min_x, 12.0f);
  EXPECT_GT(max_z - min_z, 7.5f);
}

TEST(RandomLayout, NegativeCoordinatesAndTinySpacingsKeepTheRule) {
  // Roots on both sides of the hash grid's zero lines, with cells much smaller than the area.
  const CharactersSpec spec = random_of(400, 6.0f, 6.0f, 0.15f, glm::vec3(-0.5f, 0.0f, 0.5f));
  const auto crowd = generate_crowd(spec, 77);
  ASSERT_EQ(crowd.size(), 400u);
  for (std::size_t i = 0; i < crowd.size(); ++i)
    for (std::size_t j = i + 1; j < crowd.size(); ++j)
      ASSERT_GE(glm::distance(crowd[i].position, crowd[j].position), 0.15f) << i << " " << j;
}

TEST(RandomLayout, SameSeedSamePositionsOtherSeedOtherPositions) {
  const CharactersSpec spec = random_of(60, 10.0f, 10.0f, 0.9f, glm::vec3(0.0f));
  const auto a = generate_crowd(spec, 5);
  const auto b = generate_crowd(spec, 5);
  const auto c = generate_crowd(spec, 6);
  std::size_t moved = 0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].position, b[i].position);
    moved += a[i].position != c[i].position;
  }
  EXPECT_GT(moved, 55u);
}

TEST(RandomLayout, PositionsDoNotDependOnTheOtherOptions) {
  // The layout draws from its own stream: heading jitter, scale or kinds cannot move anyone.
  CharactersSpec spec = random_of(50, 12.0f, 12.0f, 1.0f, glm::vec3(0.0f));
  CharactersSpec other = spec;
  other.facing_jitter = 1.0f;
  other.scale = {0.2f, 3.0f};
  other.kinds.resize(3);
  const auto a = generate_crowd(spec, 12);
  const auto b = generate_crowd(other, 12);
  for (std::size_t i = 0; i < a.size(); ++i) EXPECT_EQ(a[i].position, b[i].position);
}

TEST(RandomLayout, TooDenseSaysHowManyFit) {
  // Discs of diameter 1 in a 2 m × 2 m square: at most a handful fit, never 50.
  const CharactersSpec spec = random_of(50, 2.0f, 2.0f, 1.0f, glm::vec3(0.0f));
  try {
    (void)generate_crowd(spec, 1);
    FAIL() << "no error";
  } catch (const InputError& e) {
    const std::string message = e.what();
    EXPECT_THAT(message, AllOf(HasSubstr("characters.layout: only "), HasSubstr(" of 50 characters fit"),
                               HasSubstr("min_spacing"), HasSubstr("enlarge \"size\" or lower \"min_spacing\"")));
    const std::size_t at = message.find("only ") + 5;
    const int fit = std::stoi(message.substr(at));
    EXPECT_GE(fit, 1);
    // Discs of radius 0.5 about the roots do not overlap and lie in the 3 m × 3 m square:
    // at most 9 / (π / 4) ≈ 11.5 of them.
    EXPECT_LE(fit, 11);
  }
}

TEST(SceneLayout, ReadsRingAndRandomFields) {
  const Scene ring = parse_scene(R"({"characters": {"count": 8,
      "layout": {"kind": "ring", "spacing": 2, "radius": 4, "center": [1, 0, 1], "jitter": 0.1, "face_center": false}}})",
                                 "s.json");
  const LayoutSpec& r = ring.characters.layout;
  EXPECT_EQ(r.kind, LayoutKind::Ring);
  EXPECT_EQ(r.spacing, 2.0f);
  EXPECT_EQ(r.radius, 4.0f);
  EXPECT_EQ(r.center, glm::vec3(1, 0, 1));
  EXPECT_EQ(r.position_jitter, 0.1f);
  EXPECT_FALSE(r.face_center);
  EXPECT_TRUE(parse_scene(R"({"characters": {"count": 8, "layout": {"kind": "ring"}}})", "s.json")
                  .characters.layout.face_center);

  const Scene scatter = parse_scene(R"({"characters": {"count": 8,
      "layout": {"kind": "random", "size": [30, 12.5], "min_spacing": 0.75, "center": [0, 0, -5]}}})",
                                    "s.json");
  const LayoutSpec& s = scatter.characters.layout;
  EXPECT_EQ(s.kind, LayoutKind::Random);
  EXPECT_EQ(s.width, 30.0f);
  EXPECT_EQ(s.depth, 12.5f);
  EXPECT_EQ(s.min_spacing, 0.75f);
  EXPECT_EQ(s.center, glm::vec3(0, 0, -5));
}

}  // namespace
}  // namespace crowd::retarget
