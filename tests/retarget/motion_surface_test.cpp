#include "retarget/method/motion_surface.h"

#include <cmath>
#include <cstdint>
#include <limits>
#include <numbers>
#include <random>
#include <string>
#include <vector>

#include <gmock/gmock.h>
#include <glm/geometric.hpp>
#include <glm/gtc/quaternion.hpp>
#include <gtest/gtest.h>

#include "retarget/scene/input_error.h"
#include "tests/retarget/random_geometry.h"

namespace crowd::retarget {
namespace {

using test::uniform;
using test::random_rotation;
using test::random_vector;
using test::finite;
using test::expect_near;

using ::testing::HasSubstr;

constexpr float kPi = std::numbers::pi_v<float>;

void expect_orthonormal(const MotionSurface& s) {
  EXPECT_NEAR(glm::length(s.u_axis), 1.0f, 1e-5f);
  EXPECT_NEAR(glm::length(s.v_axis), 1.0f, 1e-5f);
  EXPECT_NEAR(glm::dot(s.u_axis, s.v_axis), 0.0f, 1e-5f);
}

TEST(MotionSurfaceTest, PlaneFitIsExactForPlanarPointsUnderRandomRigidMotions) {
  for (std::uint32_t seed = 1; seed <= 25; ++seed) {
    std::mt19937 rng(seed);
    const glm::mat3 rotation = random_rotation(rng);
    const glm::vec3 translation = random_vector(rng, 3.0f);
    std::vector<glm::vec3> points;
    for (int k = 0; k < 40; ++k)
      points.push_back(rotation * glm::vec3(uniform(rng, -0.5f, 0.5f), uniform(rng, -0.3f, 0.3f), 0.0f) + translation);
    const MotionSurface s = fit_motion_surface(points, 3, translation);
    SCOPED_TRACE(seed);
    ASSERT_EQ(s.kind, SurfaceKind::Plane);
    EXPECT_LT(s.fit_residual, 1e-5f);
    expect_orthonormal(s);
    const glm::vec3 normal = glm::cross(s.u_axis, s.v_axis);
    EXPECT_GT(std::abs(glm::dot(normal, rotation * glm::vec3(0, 0, 1))), 1.0f - 1e-5f);
    // The documented sign: positive z (then x, then y) whatever the eigen solver returned.
    const float key = std::abs(normal.z) > 1e-6f ? normal.z : std::abs(normal.x) > 1e-6f ? normal.x : normal.y;
    EXPECT_GT(key, 0.0f);
    // The axes do not depend on the order of the points.
    const std::vector<glm::vec3> reversed(points.rbegin(), points.rend());
    const MotionSurface again = fit_motion_surface(reversed, 3, translation);
    expect_near(again.u_axis, s.u_axis, 1e-5f);
    expect_near(again.v_axis, s.v_axis, 1e-5f);
    for (const glm::vec3& p : points) {
      EXPECT_NEAR(glm::dot(p - s.origin, normal), 0.0f, 2e-5f);
      expect_near(s.point(s.chart(p)), p, 2e-5f);
    }
  }
}

TEST(MotionSurfaceTest, PlaneResidualIsTheRmsOfKnownOffsets) {
  // Points at z = ±0.01 alternately in a wide square: the TLS plane is z = 0, residual 0.01.
  std::vector<glm::vec3> points;
  for (int k = 0; k < 100; ++k)
    points.push_back({static_cast<float>(k % 10) * 0.1f, static_cast<float>(k / 10) * 0.1f,
                      (k % 10 + k / 10) % 2 ? 0.01f : -0.01f});
  const MotionSurface s = fit_motion_surface(points, 3, glm::vec3(0, 0, -5), {SurfaceKind::Plane});
  EXPECT_NEAR(s.fit_residual, 0.01f, 1e-5f);
  expect_near(glm::cross(s.u_axis, s.v_axis), {0, 0, 1}, 1e-4f);
}

TEST(MotionSurfaceTest, PlaneWithRepeatedInPlaneVarianceKeepsItsNormal) {
  // A regular polygon: the two in-plane eigenvalues are equal, where closed-form eigen solvers
  // lose the eigenvectors.
  for (std::uint32_t seed = 1; seed <= 10; ++seed) {
    std::mt19937 rng(seed);
    const glm::mat3 rotation = random_rotation(rng);
    std::vector<glm::vec3> points;
    for (int k = 0; k < 12; ++k) {
      const float a = 2 * kPi * static_cast<float>(k) / 12.0f;
      points.push_back(rotation * glm::vec3(0.4f * std::cos(a), 0.4f * std::sin(a), 0.0f));
    }
    const MotionSurface s = fit_motion_surface(points, 3, glm::vec3(0, 0, 0), {SurfaceKind::Plane});
    EXPECT_LT(s.fit_residual, 1e-6f);
    EXPECT_GT(std::abs(glm::dot(glm::cross(s.u_axis, s.v_axis), rotation * glm::vec3(0, 0, 1))), 1.0f - 1e-5f);
  }
}

TEST(MotionSurfaceTest, SphereIsChosenForPointsOnAReachShell) {
  for (std::uint32_t seed = 1; seed <= 15; ++seed) {
    std::mt19937 rng(seed);
    const glm::vec3 root = random_vector(rng, 2.0f);
    const glm::mat3 rotation = random_rotation(rng);
    const float radius = uniform(rng, 0.3f, 1.0f);
    std::vector<glm::vec3> points;
    for (int k = 0; k < 60; ++k) {
      const float lambda = uniform(rng, -1.0f, 1.0f), phi = uniform(rng, -0.8f, 0.8f);
      const glm::vec3 local(std::cos(phi) * std::sin(lambda), std::sin(phi), std::cos(phi) * std::cos(lambda));
      points.push_back(root + radius * (rotation * local));
    }
    const MotionSurface s = fit_motion_surface(points, 3, root);
    SCOPED_TRACE(seed);
    ASSERT_EQ(s.kind, SurfaceKind::Sphere);
    EXPECT_NEAR(s.radius, radius, 1e-5f);
    expect_near(s.center, root, 0.0f);
    EXPECT_LT(s.fit_residual, 1e-5f);
    expect_orthonormal(s);
    // The chart centre looks at the middle of the cap.
    EXPECT_GT(glm::dot(glm::cross(s.u_axis, s.v_axis), rotation * glm::vec3(0, 0, 1)), 0.9f);
    for (const glm::vec3& p : points) expect_near(s.point(s.chart(p)), p, 2e-5f);
  }
}

TEST(MotionSurfaceTest, ChoiceFollowsToleranceAndResidualOrder) {
  // A shallow cap (radius 10 about a root far behind, 0.2 wide): the plane is within 2 % of
  // the extent, but the sphere fits exactly, so the sphere wins.
  std::vector<glm::vec3> cap;
  for (int k = 0; k < 30; ++k) {
    const float a = -0.01f + 0.02f * static_cast<float>(k) / 29.0f;
    const float b = 0.005f * static_cast<float>(k % 3);
    cap.push_back(10.0f * glm::vec3(std::cos(b) * std::sin(a), std::sin(b), std::cos(b) * std::cos(a)) -
                  glm::vec3(0, 0, 10));
  }
  const MotionSurface cap_fit = fit_motion_surface(cap, 3, glm::vec3(0, 0, -10));
  EXPECT_EQ(cap_fit.kind, SurfaceKind::Sphere);
  // A noisy square (±0.05 m about z = 0) around the root: the plane fits better than the sphere
  // but misses the 2 % tolerance, so the sphere is taken; a 5 % tolerance takes the plane.
  std::vector<glm::vec3> noisy;
  for (int k = 0; k < 100; ++k)
    noisy.push_back({0.1f * static_cast<float>(k % 10), 0.1f * static_cast<float>(k / 10),
                     (k % 10 + k / 10) % 2 ? 0.05f : -0.05f});
  EXPECT_EQ(fit_motion_surface(noisy, 3, glm::vec3(0.45f, 0.45f, 0)).kind, SurfaceKind::Sphere);
  SurfaceFitOptions loose;
  loose.planar_tolerance = 0.05f;
  const MotionSurface noisy_plane = fit_motion_surface(noisy, 3, glm::vec3(0.45f, 0.45f, 0), loose);
  EXPECT_EQ(noisy_plane.kind, SurfaceKind::Plane);
  EXPECT_NEAR(noisy_plane.fit_residual, 0.05f, 1e-5f);
}

TEST(MotionSurfaceTest, ForceOverridesTheChoice) {
  std::vector<glm::vec3> shell, flat;
  for (int k = 0; k < 20; ++k) {
    const float a = static_cast<float>(k) * 0.1f;
    shell.push_back(glm::vec3(0.5f * std::sin(a) * std::cos(a), 0.3f * std::sin(a * 0.7f), 0.0f));
    shell.back().z = std::sqrt(0.25f - glm::dot(shell.back(), shell.back()));
    flat.push_back({0.1f * a, std::sin(a), 0.3f});
  }
  ASSERT_EQ(fit_motion_surface(shell, 3, glm::vec3(0)).kind, SurfaceKind::Sphere);
  EXPECT_EQ(fit_motion_surface(shell, 3, glm::vec3(0), {SurfaceKind::Plane}).kind, SurfaceKind::Plane);
  ASSERT_EQ(fit_motion_surface(flat, 3, glm::vec3(0)).kind, SurfaceKind::Plane);
  const MotionSurface forced = fit_motion_surface(flat, 3, glm::vec3(0), {SurfaceKind::Sphere});
  EXPECT_EQ(forced.kind, SurfaceKind::Sphere);
  float mean = 0.0f;
  for (const glm::vec3& p : flat) mean += glm::length(p) / static_cast<float>(flat.size());
  EXPECT_NEAR(forced.radius, mean, 1e-5f);
  EXPECT_GT(forced.fit_residual, 0.0f);
}

TEST(MotionSurfaceTest, TwoDimensionalCurveGetsTheXyPlaneThroughItsCentroid) {
  const std::vector<glm::vec3> points{{0, 0, 0}, {1, 0, 0}, {1, 2, 0}, {0, 2, 0}};
  const MotionSurface s = fit_motion_surface(points, 2, glm::vec3(5, 5, 5), {SurfaceKind::Plane});
  EXPECT_EQ(s.kind, SurfaceKind::Plane);
  expect_near(s.origin, {0.5f, 1.0f, 0.0f}, 1e-6f);
  expect_near(s.u_axis, {1, 0, 0}, 0.0f);
  expect_near(s.v_axis, {0, 1, 0}, 0.0f);
  EXPECT_EQ(s.fit_residual, 0.0f);
  EXPECT_EQ(s.chart({1, 2, 0}), glm::vec2(0.5f, 1.0f));
  EXPECT_THROW(fit_motion_surface(points, 2, glm::vec3(0), {SurfaceKind::Sphere}), InputError);
}

TEST(MotionSurfaceTest, AxisSignsFollowTheDocumentedConventions) {
  struct Case {
    std::vector<glm::vec3> points;
    glm::vec3 normal, u, v;
  };
  const std::vector<Case> cases{
      // Frontal plane z = 1: normal +Z, v +Y, u +X (the 2D chart).
      {{{0, 0, 1}, {1, 0, 1}, {0, 1, 1}, {1, 1, 1}}, {0, 0, 1}, {1, 0, 0}, {0, 1, 0}},
      // Horizontal plane y = 2: normal +Y, v -Z, u +X.
      {{{0, 2, 0}, {1, 2, 0}, {0, 2, 1}, {1, 2, 1}}, {0, 1, 0}, {1, 0, 0}, {0, 0, -1}},
      // Sagittal plane x = -1: normal +X, v +Y, u -Z.
      {{{-1, 0, 0}, {-1, 1, 0}, {-1, 0, 1}, {-1, 1, 1}}, {1, 0, 0}, {0, 0, -1}, {0, 1, 0}},
  };
  for (const Case& c : cases) {
    const MotionSurface s = fit_motion_surface(c.points, 3, glm::vec3(0), {SurfaceKind::Plane});
    expect_near(glm::cross(s.u_axis, s.v_axis), c.normal, 1e-6f);
    expect_near(s.u_axis, c.u, 1e-6f);
    expect_near(s.v_axis, c.v, 1e-6f);
  }
}

TEST(MotionSurfaceTest, SphereChartFollowsItsFormula) {
  MotionSurface s;
  s.kind = SurfaceKind::Sphere;
  s.center = {1, 2, 3};
  s.radius = 0.5f;
  s.u_axis = {0, 0, -1};
  s.v_axis = {0, 1, 0};  // w = cross(u, v) = +X
  const float quarter = 0.5f * kPi * s.radius;
  expect_near(s.point({0, 0}), s.center + glm::vec3(0.5f, 0, 0), 1e-6f);
  expect_near(s.point({quarter, 0}), s.center + 0.5f * s.u_axis, 1e-6f);
  expect_near(s.point({0, quarter}), s.center + 0.5f * s.v_axis, 1e-6f);
  expect_near(s.point({-quarter, 0}), s.center - 0.5f * s.u_axis, 1e-6f);
  const glm::vec2 uv(0.3f, -0.2f);
  expect_near(s.normal(uv), (s.point(uv) - s.center) / s.radius, 1e-6f);
  // Central projection: a point twice as far out has the same chart coordinates.
  const glm::vec3 outside = s.center + 2.0f * (s.point(uv) - s.center);
  EXPECT_NEAR(s.chart(outside).x, uv.x, 1e-6f);
  EXPECT_NEAR(s.chart(outside).y, uv.y, 1e-6f);
  expect_near(s.project(outside), s.point(uv), 1e-6f);
}

TEST(MotionSurfaceTest, ChartRoundTripsOnBothKinds) {
  std::mt19937 rng(7);
  for (int trial = 0; trial < 20; ++trial) {
    MotionSurface plane;
    const glm::mat3 rotation = random_rotation(rng);
    plane.origin = random_vector(rng, 2.0f);
    plane.u_axis = rotation * glm::vec3(1, 0, 0);
    plane.v_axis = rotation * glm::vec3(0, 1, 0);
    MotionSurface sphere = plane;
    sphere.kind = SurfaceKind::Sphere;
    sphere.center = plane.origin;
    sphere.radius = uniform(rng, 0.2f, 2.0f);
    for (int k = 0; k < 20; ++k) {
      const glm::vec2 uv_plane(uniform(rng, -1, 1), uniform(rng, -1, 1));
      const glm::vec2 plane_back = plane.chart(plane.point(uv_plane));
      EXPECT_NEAR(plane_back.x, uv_plane.x, 1e-5f);
      EXPECT_NEAR(plane_back.y, uv_plane.y, 1e-5f);
      const glm::vec2 uv_sphere(uniform(rng, -0.95f, 0.95f) * kPi * sphere.radius,
                                uniform(rng, -0.45f, 0.45f) * kPi * sphere.radius);
      const glm::vec2 sphere_back = sphere.chart(sphere.point(uv_sphere));
      EXPECT_NEAR(sphere_back.x, uv_sphere.x, 1e-5f);
      EXPECT_NEAR(sphere_back.y, uv_sphere.y, 1e-5f);
    }
  }
}

TEST(MotionSurfaceTest, DegenerateInputGivesADocumentedPlaneNeverNan) {
  std::vector<glm::vec3> along_x, along_z, coincident;
  for (int k = 0; k < 5; ++k) {
    along_x.push_back({0.1f * static_cast<float>(k), 0.5f, 0.2f});
    along_z.push_back({0.3f, 0.1f, 0.1f * static_cast<float>(k)});
    coincident.push_back({0.2f, 0.3f, 0.4f});
  }
  const MotionSurface line_x = fit_motion_surface(along_x, 3, glm::vec3(0));
  EXPECT_EQ(line_x.kind, SurfaceKind::Plane);
  expect_near(glm::cross(line_x.u_axis, line_x.v_axis), {0, 0, 1}, 1e-6f);
  EXPECT_LT(line_x.fit_residual, 1e-7f);
  const MotionSurface line_z = fit_motion_surface(along_z, 3, glm::vec3(0), {SurfaceKind::Plane});
  expect_near(glm::cross(line_z.u_axis, line_z.v_axis), {1, 0, 0}, 1e-6f);
  const MotionSurface point = fit_motion_surface(coincident, 3, glm::vec3(0));
  EXPECT_EQ(point.kind, SurfaceKind::Plane);
  expect_near(point.origin, {0.2f, 0.3f, 0.4f}, 1e-6f);
  expect_near(glm::cross(point.u_axis, point.v_axis), {0, 0, 1}, 1e-6f);

  // Everything at the chain root: the plane in auto mode, an error when a sphere is forced.
  const std::vector<glm::vec3> at_root(4, glm::vec3(1, 1, 1));
  EXPECT_EQ(fit_motion_surface(at_root, 3, glm::vec3(1, 1, 1)).kind, SurfaceKind::Plane);
  EXPECT_THROW(fit_motion_surface(at_root, 3, glm::vec3(1, 1, 1), {SurfaceKind::Sphere}), InputError);

  // A full great circle about the root: no mean direction, so the first point's is used.
  std::vector<glm::vec3> ring;
  for (int k = 0; k < 16; ++k) {
    const float a = 2 * kPi * static_cast<float>(k) / 16.0f;
    ring.push_back({0.5f * std::cos(a), 0.0f, 0.5f * std::sin(a)});
  }
  const MotionSurface around = fit_motion_surface(ring, 3, glm::vec3(0), {SurfaceKind::Sphere});
  expect_near(glm::cross(around.u_axis, around.v_axis), {1, 0, 0}, 1e-6f);
  expect_near(around.v_axis, {0, 1, 0}, 1e-6f);

  // A degenerate sphere never produces NaN.
  MotionSurface zero;
  zero.kind = SurfaceKind::Sphere;
  zero.center = {1, 2, 3};
  EXPECT_EQ(zero.point({1, 1}), zero.center);
  EXPECT_EQ(zero.chart({4, 5, 6}), glm::vec2(0.0f));
  EXPECT_TRUE(finite(zero.normal({1, 1})));
  MotionSurface tiny = zero;
  tiny.radius = 1e-30f;
  EXPECT_TRUE(finite(tiny.point({1e30f, -1e30f})));
  EXPECT_TRUE(finite(tiny.normal({1e30f, -1e30f})));
  MotionSurface unit = zero;
  unit.radius = 1.0f;
  EXPECT_EQ(unit.chart(unit.center), glm::vec2(0.0f));
  EXPECT_TRUE(finite(unit.point(unit.chart({1, 2 + 1, 3}))));  // a chart pole
}

TEST(MotionSurfaceTest, RejectsBadInputNamingTheField) {
  const std::vector<glm::vec3> two{{0, 0, 0}, {1, 0, 0}};
  const std::vector<glm::vec3> three{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
  std::vector<glm::vec3> with_nan = three;
  with_nan[2].y = std::numeric_limits<float>::quiet_NaN();
  auto message = [](auto&& call) {
    try {
      call();
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_THAT(message([&] { fit_motion_surface(two, 3, glm::vec3(0)); }), HasSubstr("at least 3 points"));
  EXPECT_THAT(message([&] { fit_motion_surface(with_nan, 3, glm::vec3(0)); }), HasSubstr("points[2]"));
  EXPECT_THAT(message([&] { fit_motion_surface(three, 4, glm::vec3(0)); }), HasSubstr("dimension"));
  EXPECT_THAT(message([&] { fit_motion_surface(three, 3, glm::vec3(std::numeric_limits<float>::infinity())); }),
              HasSubstr("chain_root"));
  SurfaceFitOptions negative;
  negative.planar_tolerance = -1.0f;
  EXPECT_THAT(message([&] { fit_motion_surface(three, 3, glm::vec3(0), negative); }),
              HasSubstr("planar_tolerance"));
}

TEST(MotionSurfaceTest, KindNames) {
  EXPECT_EQ(to_string(SurfaceKind::Plane), "plane");
  EXPECT_EQ(to_string(SurfaceKind::Sphere), "sphere");
}

}  // namespace
}  // namespace crowd::retarget
