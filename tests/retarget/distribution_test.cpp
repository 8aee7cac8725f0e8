#include "retarget/scene/distribution.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>

#include <gtest/gtest.h>

#include "retarget/scene/random.h"

namespace crowd::retarget {
namespace {

constexpr float kLastUnit = 1.0f - 0x1p-24f;  // the largest draw Random::unit gives

Distribution normal(float mean, float stddev, float min, float max) {
  Distribution d;
  d.kind = DistributionKind::Normal;
  d.mean = mean;
  d.stddev = stddev;
  d.min = min;
  d.max = max;
  return d;
}

TEST(Distribution, ConstantAlwaysGivesItsValue) {
  const Distribution d = constant_distribution(0.37f);
  for (const float u1 : {0.0f, 0.25f, 0.5f, kLastUnit})
    for (const float u2 : {0.0f, 0.7f, kLastUnit}) EXPECT_EQ(d.sample(u1, u2), 0.37f);
}

TEST(Distribution, UniformMapsTheFirstDrawOntoItsRangeAndIgnoresTheSecond) {
  const Distribution d{0.5f, 2.5f};
  EXPECT_EQ(d.sample(0.0f, 0.9f), 0.5f);
  EXPECT_EQ(d.sample(0.5f, 0.1f), 1.5f);
  EXPECT_EQ(d.sample(0.25f, 0.0f), 1.0f);
  for (const float u2 : {0.0f, 0.3f, kLastUnit}) EXPECT_EQ(d.sample(0.75f, u2), d.sample(0.75f, 0.0f));
  EXPECT_LE(d.sample(kLastUnit, 0.0f), 2.5f);
  EXPECT_GT(d.sample(kLastUnit, 0.0f), 2.49999f);
}

// Every draw Random::unit can give, for ranges whose arithmetic rounds upward near the top: the
// sample never leaves [min, max] (the cap against rounding) and never decreases with the draw.
TEST(Distribution, UniformStaysInsideItsBoundsForEveryDraw) {
  for (const Distribution d : {Distribution{0.1f, 0.3f}, Distribution{-1e6f, 1e6f}, Distribution{0.7f, 1.35f},
                               Distribution{1.0f, 1.0f + 0x1p-20f}}) {
    SCOPED_TRACE(d.min);
    float previous = d.min;
    bool inside = true, monotonic = true;
    for (std::uint32_t k = 0; k < (1u << 24); ++k) {
      const float x = d.sample(static_cast<float>(k) * 0x1p-24f, 0.5f);
      inside = inside && x >= d.min && x <= d.max;
      monotonic = monotonic && x >= previous;
      previous = x;
    }
    EXPECT_TRUE(inside);
    EXPECT_TRUE(monotonic);
    EXPECT_EQ(d.sample(0.0f, 0.5f), d.min);
  }
}

TEST(Distribution, UniformHasTheMeanAndSpreadOfItsRange) {
  const Distribution d{2.0f, 6.0f};
  Random random(17);
  constexpr int kDraws = 200000;
  double sum = 0.0, squares = 0.0;
  float low = 10.0f, high = 0.0f;
  for (int i = 0; i < kDraws; ++i) {
    const float u1 = random.unit();
    const float x = d.sample(u1, random.unit());
    sum += x;
    squares += double(x) * x;
    low = std::min(low, x);
    high = std::max(high, x);
  }
  const double mean = sum / kDraws;
  const double variance = squares / kDraws - mean * mean;
  EXPECT_NEAR(mean, 4.0, 0.01);
  EXPECT_NEAR(variance, 16.0 / 12.0, 0.01);
  EXPECT_GE(low, 2.0f);
  EXPECT_LT(low, 2.001f);
  EXPECT_LE(high, 6.0f);
  EXPECT_GT(high, 5.999f);
}

TEST(Distribution, NormalHasItsMeanAndStandardDeviation) {
  // Clamps far out (±10σ) so that they do not bias the moments.
  const Distribution d = normal(1.5f, 0.2f, -0.5f, 3.5f);
  Random random(2024);
  constexpr int kDraws = 400000;
  double sum = 0.0, squares = 0.0;
  int within_one = 0, within_two = 0;
  for (int i = 0; i < kDraws; ++i) {
    const float u1 = random.unit();
    const float x = d.sample(u1, random.unit());
    ASSERT_TRUE(std::isfinite(x));
    sum += x;
    squares += double(x) * x;
    within_one += std::abs(x - 1.5f) < 0.2f;
    within_two += std::abs(x - 1.5f) < 0.4f;
  }
  const double mean = sum / kDraws;
  const double stddev = std::sqrt(squares / kDraws - mean * mean);
  // The standard error of the mean is 0.2 / sqrt(400000) ≈ 3e-4; of the stddev about 2e-4.
  EXPECT_NEAR(mean, 1.5, 2e-3);
  EXPECT_NEAR(stddev, 0.2, 2e-3);
  EXPECT_NEAR(double(within_one) / kDraws, 0.6827, 0.005);
  EXPECT_NEAR(double(within_two) / kDraws, 0.9545, 0.005);
}

TEST(Distribution, NormalIsClampedToItsBounds) {
  // Clamps at mean ± 1σ: about 15.9% of the draws land exactly on each bound.
  const Distribution d = normal(0.0f, 1.0f, -1.0f, 1.0f);
  Random random(5);
  constexpr int kDraws = 200000;
  int at_min = 0, at_max = 0;
  for (int i = 0; i < kDraws; ++i) {
    const float u1 = random.unit();
    const float x = d.sample(u1, random.unit());
    ASSERT_GE(x, -1.0f);
    ASSERT_LE(x, 1.0f);
    at_min += x == -1.0f;
    at_max += x == 1.0f;
  }
  EXPECT_NEAR(double(at_min) / kDraws, 0.1587, 0.005);
  EXPECT_NEAR(double(at_max) / kDraws, 0.1587, 0.005);
}

TEST(Distribution, NormalExtremeDrawsAreFiniteAndClamped) {
  const Distribution d = normal(1.0f, 0.22f, 0.5f, 1.5f);
  EXPECT_EQ(d.sample(0.0f, 0.3f), 1.0f);  // Box–Muller radius 0: the mean
  for (const float u2 : {0.0f, 0.25f, 0.5f, 0.75f, kLastUnit}) {
    const float x = d.sample(kLastUnit, u2);  // the largest radius Random can give
    EXPECT_TRUE(std::isfinite(x));
    EXPECT_GE(x, 0.5f);
    EXPECT_LE(x, 1.5f);
  }
  EXPECT_EQ(d.sample(kLastUnit, 0.0f), 1.5f);   // cos 0 = 1: far above, clamped to max
  EXPECT_EQ(d.sample(kLastUnit, 0.5f), 0.5f);   // cos π = −1: far below, clamped to min
  // A zero standard deviation is a constant at the mean.
  const Distribution fixed = normal(0.8f, 0.0f, 0.5f, 1.5f);
  for (const float u1 : {0.0f, 0.5f, kLastUnit}) EXPECT_EQ(fixed.sample(u1, 0.3f), 0.8f);
}

}  // namespace
}  // namespace crowd::retarget
