#include "retarget/scene/crowd.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <random>
#include <set>
#include <tuple>
#include <vector>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

namespace crowd::retarget {
namespace {

CharactersSpec spec_of(int count) {
  CharactersSpec spec;
  spec.count = count;
  spec.layout.spacing = 2.0f;
  spec.scale = {0.5f, 1.5f};
  return spec;
}

bool identical(const std::vector<Character>& a, const std::vector<Character>& b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i) {
    const auto bits = [](const Character& c) {
      return std::make_tuple(c.position.x, c.position.y, c.position.z, c.yaw, c.scale, c.tint.r, c.tint.g,
                             c.tint.b);
    };
    if (bits(a[i]) != bits(b[i])) return false;
  }
  return true;
}

TEST(GenerateCrowd, NoCountNoCharacters) {
  EXPECT_TRUE(generate_crowd(spec_of(0), 1).empty());
  EXPECT_TRUE(generate_crowd(spec_of(-4), 1).empty());
  EXPECT_EQ(generate_crowd(spec_of(7), 1).size(), 7u);
}

TEST(GenerateCrowd, GridPositionsAreAnalytic) {
  CharactersSpec spec = spec_of(5);
  spec.layout.columns = 2;
  spec.layout.center = {10.0f, 0.5f, -4.0f};
  const auto crowd = generate_crowd(spec, 3);
  // Three rows of two, two and one; row 0 at the front (+Z); the short last row is centred.
  const glm::vec3 expected[] = {{9, 0.5f, -2}, {11, 0.5f, -2}, {9, 0.5f, -4}, {11, 0.5f, -4}, {10, 0.5f, -6}};
  ASSERT_EQ(crowd.size(), 5u);
  for (std::size_t i = 0; i < 5; ++i) EXPECT_EQ(crowd[i].position, expected[i]) << "character " << i;
}

TEST(GenerateCrowd, ZeroColumnsMakesASquareishGrid) {
  for (const int count : {1, 4, 10, 16, 17, 300}) {
    CharactersSpec spec = spec_of(count);
    std::set<float> xs, zs;
    for (const Character& c : generate_crowd(spec, 1)) {
      xs.insert(c.position.x);
      zs.insert(c.position.z);
    }
    const auto columns = static_cast<std::size_t>(std::ceil(std::sqrt(double(count))));
    const std::size_t rows = (static_cast<std::size_t>(count) + columns - 1) / columns;
    EXPECT_EQ(zs.size(), rows) << count;
    EXPECT_GE(xs.size(), columns) << count;  // a shorter, centred last row adds its own columns
    EXPECT_FLOAT_EQ(*zs.begin() + *zs.rbegin(), 0.0f) << count;  // rows centred on the centre
  }
}

TEST(GenerateCrowd, JitterStaysWithinHalfTheSpacingFraction) {
  CharactersSpec spec = spec_of(400);
  spec.layout.columns = 20;
  spec.layout.position_jitter = 0.5f;
  CharactersSpec still = spec;
  still.layout.position_jitter = 0.0f;
  const auto moved = generate_crowd(spec, 11);
  const auto grid = generate_crowd(still, 11);
  float largest = 0.0f;
  for (std::size_t i = 0; i < moved.size(); ++i) {
    const glm::vec3 offset = moved[i].position - grid[i].position;
    EXPECT_EQ(offset.y, 0.0f);
    largest = std::max({largest, std::abs(offset.x), std::abs(offset.z)});
  }
  EXPECT_LE(largest, 0.5f * 2.0f / 2.0f);
  EXPECT_GT(largest, 0.4f);  // the jitter is used, not just bounded
}

TEST(GenerateCrowd, ScaleIsUniformWithinRange) {
  const auto crowd = generate_crowd(spec_of(2000), 5);
  float low = 10.0f, high = 0.0f, sum = 0.0f;
  for (const Character& c : crowd) {
    EXPECT_GE(c.scale, 0.5f);
    EXPECT_LE(c.scale, 1.5f);
    low = std::min(low, c.scale);
    high = std::max(high, c.scale);
    sum += c.scale;
  }
  EXPECT_LT(low, 0.52f);
  EXPECT_GT(high, 1.48f);
  EXPECT_NEAR(sum / 2000.0f, 1.0f, 0.03f);

  CharactersSpec fixed = spec_of(10);
  fixed.scale = {0.8f, 0.8f};
  for (const Character& c : generate_crowd(fixed, 5)) EXPECT_EQ(c.scale, 0.8f);
}

TEST(GenerateCrowd, HeadingIsFacingPlusBoundedJitter) {
  CharactersSpec spec = spec_of(500);
  spec.facing = 1.0f;
  for (const Character& c : generate_crowd(spec, 2)) EXPECT_EQ(c.yaw, 1.0f);
  spec.facing_jitter = 0.25f;
  float spread = 0.0f;
  for (const Character& c : generate_crowd(spec, 2)) {
    EXPECT_LE(std::abs(c.yaw - 1.0f), 0.25f);
    spread = std::max(spread, std::abs(c.yaw - 1.0f));
  }
  EXPECT_GT(spread, 0.2f);
}

TEST(GenerateCrowd, TintsComeFromThePalette) {
  CharactersSpec spec = spec_of(300);
  spec.palette = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  std::set<std::tuple<float, float, float>> seen;
  for (const Character& c : generate_crowd(spec, 9)) {
    EXPECT_THAT(spec.palette, ::testing::Contains(c.tint));
    seen.emplace(c.tint.r, c.tint.g, c.tint.b);
  }
  EXPECT_EQ(seen.size(), 3u);
}

TEST(GenerateCrowd, EmptyPaletteUsesSeveralDefaultTints) {
  std::set<std::tuple<float, float, float>> seen;
  for (const Character& c : generate_crowd(spec_of(300), 9)) {
    seen.emplace(c.tint.r, c.tint.g, c.tint.b);
    EXPECT_GE(std::min({c.tint.r, c.tint.g, c.tint.b}), 0.0f);
    EXPECT_LE(std::max({c.tint.r, c.tint.g, c.tint.b}), 1.0f);
  }
  EXPECT_GE(seen.size(), 6u);
}

TEST(GenerateCrowd, SameSeedSameCrowdOtherSeedOtherCrowd) {
  CharactersSpec spec = spec_of(100);
  spec.layout.position_jitter = 0.3f;
  spec.facing_jitter = 0.2f;
  EXPECT_TRUE(identical(generate_crowd(spec, 42), generate_crowd(spec, 42)));
  const auto a = generate_crowd(spec, 42);
  const auto b = generate_crowd(spec, 43);
  std::size_t differing = 0;
  for (std::size_t i = 0; i < a.size(); ++i) differing += a[i].scale != b[i].scale;
  EXPECT_GT(differing, 90u);
}

TEST(GenerateCrowd, ChangingOneOptionKeepsTheOtherDraws) {
  CharactersSpec spec = spec_of(50);
  spec.palette = {{1, 0, 0}, {0, 1, 0}};
  CharactersSpec jittered = spec;
  jittered.layout.position_jitter = 0.8f;
  jittered.facing_jitter = 0.5f;
  const auto a = generate_crowd(spec, 8);
  const auto b = generate_crowd(jittered, 8);
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].scale, b[i].scale);
    EXPECT_EQ(a[i].tint, b[i].tint);
  }
}

// The contract is the same crowd on every platform, so the draws are pinned to std::mt19937_64,
// whose sequence the standard fixes. Since the scene format gained kinds, motion and limb groups,
// every character takes 19 draws, whatever the options (crowd.cpp), in this order: jitter x,
// jitter z, heading, scale, tint (the five of the first format), then the scale's second draw
// (every Distribution takes two), kind, phase (2), speed (2) and 2 per limb group for
// kMaxLimbGroups groups (8). So character 1's draws start at 19, not at 5 as they did.
TEST(GenerateCrowd, DrawsArePinnedToTheStandardEngine) {
  constexpr std::size_t kDrawsPerCharacter = 5 + 1 + 1 + 2 + 2 + 2 * kMaxLimbGroups;
  static_assert(kDrawsPerCharacter == 19);
  std::mt19937_64 engine(1234);
  std::vector<std::uint64_t> draws(2 * kDrawsPerCharacter);
  for (auto& bits : draws) bits = engine();
  const auto unit = [&](std::size_t character, std::size_t draw) {
    return static_cast<float>(draws[character * kDrawsPerCharacter + draw] >> 40) * 0x1p-24f;
  };
  const auto symmetric = [&](std::size_t character, std::size_t draw) { return 2.0f * unit(character, draw) - 1.0f; };

  CharactersSpec spec = spec_of(2);
  spec.palette = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  spec.layout.position_jitter = 0.5f;
  spec.facing_jitter = 0.25f;
  spec.kinds.resize(2);
  spec.kinds[0].weight = 1.0f;
  spec.kinds[1].weight = 3.0f;
  spec.limbs = {{{"left_arm"}, {0.5f, 2.5f}}, {{"right_arm"}, {0.25f, 0.75f}}};
  MotionSpec motion;
  motion.phase = {0.0f, 2.0f};
  motion.speed = {0.5f, 1.5f};
  const auto crowd = generate_crowd(spec, 1234, motion);
  ASSERT_EQ(crowd.size(), 2u);
  for (std::size_t i = 0; i < 2; ++i) {
    SCOPED_TRACE(i);
    const Character& c = crowd[i];
    // Grid of 2 in 2 columns, spacing 2: x = ∓1 at z = 0, plus jitter within ±0.5 · 2 / 2.
    EXPECT_EQ(c.position.x, (i == 0 ? -1.0f : 1.0f) + symmetric(i, 0) * 0.5f);
    EXPECT_EQ(c.position.z, 0.0f + symmetric(i, 1) * 0.5f);
    EXPECT_EQ(c.yaw, 0.0f + symmetric(i, 2) * 0.25f);
    EXPECT_EQ(c.scale, 0.5f + unit(i, 3) * 1.0f);
    EXPECT_EQ(c.tint, spec.palette[((draws[i * kDrawsPerCharacter + 4] >> 32) * 3) >> 32]);
    // Kinds by weight: kind 0 below a quarter of the total weight.
    EXPECT_EQ(c.kind, unit(i, 6) * 4.0 < 1.0 ? 0 : 1);
    EXPECT_EQ(c.phase, 0.0f + unit(i, 7) * 2.0f);
    EXPECT_EQ(c.speed, 0.5f + unit(i, 9) * 1.0f);
    EXPECT_EQ(c.limb_scale[0], 0.5f + unit(i, 11) * 2.0f);
    EXPECT_EQ(c.limb_scale[1], 0.25f + unit(i, 13) * 0.5f);
    EXPECT_EQ(c.limb_scale[2], 1.0f);  // no third group
  }
}

}  // namespace
}  // namespace crowd::retarget
