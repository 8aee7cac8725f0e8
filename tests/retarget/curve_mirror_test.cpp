#include "retarget/method/curve_mirror.h"

#include <bit>
#include <cstdint>
#include <random>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <glm/geometric.hpp>

#include "retarget/method/curve_sampling.h"
#include "retarget/method/grid_mapping.h"
#include "retarget/method/motion_surface.h"
#include "retarget/method/vector_curve.h"
#include "tests/retarget/random_geometry.h"
#include "tests/retarget/scene_test_support.h"

namespace crowd::retarget {
namespace {

// Bit for bit, so that -0 and +0 or one ulp apart count as different.
bool same_bits(float a, float b) { return std::bit_cast<std::uint32_t>(a) == std::bit_cast<std::uint32_t>(b); }
bool same_bits(glm::vec3 a, glm::vec3 b) { return same_bits(a.x, b.x) && same_bits(a.y, b.y) && same_bits(a.z, b.z); }
bool same_bits(glm::vec2 a, glm::vec2 b) { return same_bits(a.x, b.x) && same_bits(a.y, b.y); }

std::string text(glm::vec3 p) { return std::to_string(p.x) + " " + std::to_string(p.y) + " " + std::to_string(p.z); }

// The shipped hand wave: closed, 3D, on a sphere about the chain root.
VectorCurve sphere_curve() { return parse_vector_curve_json(test::hand_wave_text(), "hand_wave.json"); }

// The same vertices on their best-fit plane (a tilted plane: every axis has all three components).
VectorCurve plane_curve() {
  VectorCurve curve = sphere_curve();
  std::vector<glm::vec3> points;
  for (const CurveVertex& vertex : curve.vertices) points.push_back(vertex.position);
  SurfaceFitOptions options;
  options.force = SurfaceKind::Plane;
  curve.surface = fit_motion_surface(points, 3, glm::vec3(0.0f), options);
  curve.grid = fit_source_grid(curve.surface, points, 6, 5);
  return curve;
}

// The hand wave played as an open curve.
VectorCurve open_curve() {
  VectorCurve curve = sphere_curve();
  curve.closed = false;
  curve.period = 0.0f;
  return curve;
}

TEST(CurveMirror, ReflectsVerticesSurfaceAndGridAndKeepsEverythingElse) {
  for (const VectorCurve& curve : {sphere_curve(), plane_curve()}) {
    const VectorCurve mirrored = mirror_vector_curve(curve);
    ASSERT_EQ(mirrored.vertices.size(), curve.vertices.size());
    for (std::size_t v = 0; v < curve.vertices.size(); ++v) {
      EXPECT_TRUE(same_bits(mirrored.vertices[v].position, mirror_x(curve.vertices[v].position))) << v;
      EXPECT_EQ(mirrored.vertices[v].time, curve.vertices[v].time);
      EXPECT_EQ(mirrored.vertices[v].cusp, curve.vertices[v].cusp);
    }
    EXPECT_EQ(mirrored.closed, curve.closed);
    EXPECT_EQ(mirrored.period, curve.period);
    EXPECT_EQ(mirrored.start, curve.start);
    EXPECT_EQ(mirrored.end, curve.end);
    EXPECT_EQ(mirrored.model.bone_lengths, curve.model.bone_lengths);
    const MotionSurface& s = curve.surface;
    const MotionSurface& m = mirrored.surface;
    EXPECT_EQ(m.kind, s.kind);
    EXPECT_EQ(m.radius, s.radius);
    EXPECT_TRUE(same_bits(m.center, mirror_x(s.center)));
    EXPECT_TRUE(same_bits(m.origin, mirror_x(s.origin)));
    // u is negated as well as reflected, so the chart keeps its handedness: the new normal
    // (w = u × v) is the reflected old one, not its opposite.
    EXPECT_TRUE(same_bits(m.u_axis, -mirror_x(s.u_axis)));
    EXPECT_TRUE(same_bits(m.v_axis, mirror_x(s.v_axis)));
    crowd::test::expect_near(glm::cross(m.u_axis, m.v_axis), mirror_x(glm::cross(s.u_axis, s.v_axis)), 1e-7f);
    EXPECT_EQ(mirrored.grid.rows, curve.grid.rows);
    EXPECT_EQ(mirrored.grid.columns, curve.grid.columns);
    EXPECT_EQ(mirrored.grid.u0, -curve.grid.u1);
    EXPECT_EQ(mirrored.grid.u1, -curve.grid.u0);
    EXPECT_EQ(mirrored.grid.v0, curve.grid.v0);
    EXPECT_EQ(mirrored.grid.v1, curve.grid.v1);
    EXPECT_NO_THROW(validate_grid(mirrored.grid, "mirrored grid"));
    // Mirroring twice gives the curve back, bit for bit.
    const VectorCurve twice = mirror_vector_curve(mirrored);
    for (std::size_t v = 0; v < curve.vertices.size(); ++v)
      EXPECT_TRUE(same_bits(twice.vertices[v].position, curve.vertices[v].position));
    EXPECT_TRUE(same_bits(twice.surface.u_axis, s.u_axis));
    EXPECT_TRUE(same_bits(twice.surface.v_axis, s.v_axis));
    EXPECT_TRUE(same_bits(twice.grid.u0, curve.grid.u0));
    EXPECT_TRUE(same_bits(twice.grid.u1, curve.grid.u1));
  }
}

TEST(CurveMirror, SamplingTheMirroredCurveIsTheMirroredSampleBitForBit) {
  const PlaybackMode modes[] = {PlaybackMode::Auto, PlaybackMode::Loop, PlaybackMode::PingPong, PlaybackMode::Clamp};
  for (const VectorCurve& curve : {sphere_curve(), open_curve()}) {
    const VectorCurve mirrored = mirror_vector_curve(curve);
    for (const PlaybackMode mode : modes) {
      int checked = 0;
      // Times before the start, through several loops, on vertex times and the wrap segment.
      for (int k = -400; k <= 1200; ++k) {
        const float time = 0.00731f * static_cast<float>(k) + (k % 7 == 0 ? 0.0f : 1e-4f);
        const glm::vec3 original = sample_vector_curve(curve, time, mode);
        const glm::vec3 reflected = sample_vector_curve(mirrored, time, mode);
        ASSERT_TRUE(same_bits(reflected, mirror_x(original)))
            << to_string(mode) << " at " << time << ": " << text(reflected) << " vs " << text(mirror_x(original));
        ++checked;
      }
      for (const CurveVertex& vertex : curve.vertices) {
        const float time = vertex.time - curve.vertices.front().time;
        EXPECT_TRUE(same_bits(sample_vector_curve(mirrored, time, mode), mirror_x(sample_vector_curve(curve, time, mode))));
      }
      EXPECT_EQ(checked, 1601);
    }
  }
}

// Points on and near the curve's surface: the vertices, and random points around them.
std::vector<glm::vec3> probe_points(const VectorCurve& curve) {
  std::vector<glm::vec3> points;
  std::mt19937 rng(404);
  for (const CurveVertex& vertex : curve.vertices) {
    points.push_back(vertex.position);
    for (int i = 0; i < 20; ++i) points.push_back(vertex.position + crowd::test::random_vector(rng, 0.05f));
  }
  return points;
}

void expect_chart_is_mirrored(const VectorCurve& curve) {
  const VectorCurve mirrored = mirror_vector_curve(curve);
  int exact = 0, total = 0;
  for (const glm::vec3 p : probe_points(curve)) {
    const glm::vec2 uv = curve.surface.chart(p);
    const glm::vec2 mirrored_uv = mirrored.surface.chart(mirror_x(p));
    EXPECT_NEAR(mirrored_uv.x, -uv.x, 1e-6f) << text(p);
    EXPECT_NEAR(mirrored_uv.y, uv.y, 1e-6f) << text(p);
    exact += same_bits(mirrored_uv, glm::vec2(-uv.x, uv.y));
    ++total;
    // And back: the point of the mirrored chart at (−u, v) is the reflected point of (u, v).
    crowd::test::expect_near(mirrored.surface.point({-uv.x, uv.y}), mirror_x(curve.surface.point(uv)), 1e-6f);
  }
  // Reflection only flips signs, and both charts are sign-symmetric computations: exact.
  EXPECT_EQ(exact, total);
}

TEST(CurveMirror, ChartOfTheMirroredPointIsMinusUAndVOnASphere) {
  const VectorCurve curve = sphere_curve();
  ASSERT_EQ(curve.surface.kind, SurfaceKind::Sphere);
  expect_chart_is_mirrored(curve);
}

TEST(CurveMirror, ChartOfTheMirroredPointIsMinusUAndVOnAPlane) {
  const VectorCurve curve = plane_curve();
  ASSERT_EQ(curve.surface.kind, SurfaceKind::Plane);
  expect_chart_is_mirrored(curve);
}

TEST(CurveMirror, TheMirroredCurveLiesInTheMirroredGrid) {
  // The grid is the chart rectangle about the curve: mirrored, each vertex keeps its place in it.
  for (const VectorCurve& curve : {sphere_curve(), plane_curve()}) {
    const VectorCurve mirrored = mirror_vector_curve(curve);
    for (std::size_t v = 0; v < curve.vertices.size(); ++v) {
      const glm::vec2 uv = curve.surface.chart(curve.vertices[v].position);
      const glm::vec2 m = mirrored.surface.chart(mirrored.vertices[v].position);
      const float along = (uv.x - curve.grid.u0) / (curve.grid.u1 - curve.grid.u0);
      const float mirrored_along = (m.x - mirrored.grid.u0) / (mirrored.grid.u1 - mirrored.grid.u0);
      EXPECT_NEAR(mirrored_along, 1.0f - along, 1e-5f) << v;
      EXPECT_GE(mirrored_along, 0.0f);
      EXPECT_LE(mirrored_along, 1.0f);
    }
  }
}

}  // namespace
}  // namespace crowd::retarget
