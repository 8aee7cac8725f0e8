// Seeded random geometry and vector comparisons shared by the mapping, scaling and reach tests.
// Values come from raw generator bits, never std:: distributions, so every platform draws the
// same points.
#pragma once
#include <cmath>
#include <numbers>
#include <random>

#include <glm/geometric.hpp>
#include <glm/gtc/quaternion.hpp>
#include <glm/mat3x3.hpp>
#include <glm/vec3.hpp>
#include <gtest/gtest.h>

#include "retarget/method/vector_curve.h"
#include "retarget/method/finite.h"

namespace crowd::test {

// Uniform in [low, high).
inline float uniform(std::mt19937& rng, float low, float high) {
  return low + (high - low) * static_cast<float>(rng() >> 8) * 0x1p-24f;
}

inline glm::vec3 random_vector(std::mt19937& rng, float extent) {
  return {uniform(rng, -extent, extent), uniform(rng, -extent, extent), uniform(rng, -extent, extent)};
}

inline glm::mat3 random_rotation(std::mt19937& rng) {
  glm::vec3 axis = random_vector(rng, 1.0f);
  if (glm::length(axis) < 1e-3f) axis = {0, 1, 0};
  return glm::mat3_cast(glm::angleAxis(uniform(rng, 0, 2 * std::numbers::pi_v<float>), glm::normalize(axis)));
}

// A chart rectangle of `columns` × `rows` cells over [u0, u1] × [v0, v1].
inline retarget::SourceGrid chart_grid(int columns, int rows, float u0, float u1, float v0, float v1) {
  retarget::SourceGrid g;
  g.columns = columns;
  g.rows = rows;
  g.u0 = u0;
  g.u1 = u1;
  g.v0 = v0;
  g.v1 = v1;
  return g;
}

using retarget::finite;

inline void expect_near(glm::vec3 actual, glm::vec3 expected, float tolerance) {
  EXPECT_NEAR(actual.x, expected.x, tolerance);
  EXPECT_NEAR(actual.y, expected.y, tolerance);
  EXPECT_NEAR(actual.z, expected.z, tolerance);
}

}  // namespace crowd::test
