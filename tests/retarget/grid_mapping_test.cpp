#include "retarget/method/grid_mapping.h"

#include <cmath>
#include <cstdint>
#include <limits>
#include <numbers>
#include <utility>
#include <random>
#include <string>
#include <vector>

#include <gmock/gmock.h>
#include <glm/geometric.hpp>
#include <glm/gtc/quaternion.hpp>
#include <gtest/gtest.h>

#include "retarget/method/curve_scaling.h"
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

MotionSurface plane(glm::vec3 origin, const glm::mat3& rotation = glm::mat3(1.0f)) {
  MotionSurface s;
  s.origin = origin;
  s.u_axis = rotation * glm::vec3(1, 0, 0);
  s.v_axis = rotation * glm::vec3(0, 1, 0);
  return s;
}

MotionSurface sphere(glm::vec3 center, float radius, const glm::mat3& rotation = glm::mat3(1.0f)) {
  MotionSurface s = plane(glm::vec3(0.0f), rotation);
  s.kind = SurfaceKind::Sphere;
  s.center = center;
  s.radius = radius;
  return s;
}

SourceGrid grid(int columns, int rows, float u0, float u1, float v0, float v1) {
  return test::chart_grid(columns, rows, u0, u1, v0, v1);
}

// The surface moved by the rigid motion p -> rotation · p + translation.
MotionSurface moved(MotionSurface s, const glm::mat3& rotation, glm::vec3 translation) {
  s.origin = rotation * s.origin + translation;
  s.center = rotation * s.center + translation;
  s.u_axis = rotation * s.u_axis;
  s.v_axis = rotation * s.v_axis;
  return s;
}

// The unsigned angle between two vectors, well conditioned for small angles.
float angle(glm::vec3 a, glm::vec3 b) { return std::atan2(glm::length(glm::cross(a, b)), glm::dot(a, b)); }

glm::vec3 rotate(glm::vec3 v, glm::vec3 axis, float radians) {
  return glm::mat3_cast(glm::angleAxis(radians, glm::normalize(axis))) * v;
}

TEST(GridMappingTest, IdenticalSurfacesMapEveryPointToItself) {
  for (std::uint32_t seed = 1; seed <= 10; ++seed) {
    std::mt19937 rng(seed);
    const glm::mat3 rotation = random_rotation(rng);
    const MotionSurface flat = plane(random_vector(rng, 2.0f), rotation);
    const SourceGrid flat_grid = grid(7, 5, -0.5f, 0.5f, -0.4f, 0.3f);
    const GridMapping flat_identity(flat, flat_grid, flat, flat_grid);
    const float r = uniform(rng, 0.4f, 1.0f);
    const MotionSurface shell = sphere(random_vector(rng, 2.0f), r, rotation);
    const SourceGrid shell_grid = grid(6, 4, -0.5f * r, 0.6f * r, -0.4f * r, 0.4f * r);
    const GridMapping shell_identity(shell, shell_grid, shell, shell_grid);
    for (int k = 0; k < 50; ++k) {
      // Inside and outside the grids, on and off the surfaces.
      const glm::vec2 uv(uniform(rng, -0.8f, 0.8f), uniform(rng, -0.7f, 0.7f));
      const float h = uniform(rng, -0.2f, 0.2f);
      const glm::vec3 p = flat.point(uv) + h * flat.normal(uv);
      expect_near(map_point(flat_identity, p), p, 1e-5f);
      const glm::vec3 q = shell.point(r * uv) + h * shell.normal(r * uv);
      expect_near(map_point(shell_identity, q), q, 1e-5f);
    }
  }
}

TEST(GridMappingTest, ScaledPlanesMapAffinelyAndExactly) {
  for (std::uint32_t seed = 1; seed <= 10; ++seed) {
    std::mt19937 rng(seed);
    const glm::mat3 rotation = random_rotation(rng);
    const MotionSurface source = plane(random_vector(rng, 1.0f), rotation);
    const SourceGrid source_grid = grid(8, 6, -0.5f, 0.5f, -0.3f, 0.4f);
    const float s = uniform(rng, 0.4f, 2.5f);
    const glm::vec3 offset = random_vector(rng, 1.0f);
    MotionSurface target = source;
    target.origin = s * source.origin + offset;
    const SourceGrid target_grid = grid(8, 6, s * -0.5f, s * 0.5f, s * -0.3f, s * 0.4f);
    const GridMapping mapping(source, source_grid, target, target_grid, s);
    for (int k = 0; k < 50; ++k) {
      const glm::vec3 p = source.point({uniform(rng, -0.9f, 0.9f), uniform(rng, -0.6f, 0.7f)}) +
                          uniform(rng, -0.2f, 0.2f) * source.normal({0, 0});
      expect_near(map_point(mapping, p), s * p + offset, 2e-5f);
    }
  }
}

TEST(GridMappingTest, CharacterMappingOfAPlaneIsThePlacement) {
  std::mt19937 rng(5);
  for (int trial = 0; trial < 10; ++trial) {
    const MotionSurface source = plane(random_vector(rng, 0.5f), random_rotation(rng));
    const SourceGrid source_grid = grid(8, 8, -0.4f, 0.4f, -0.4f, 0.4f);
    PlacementInput input;
    input.ratio = uniform(rng, 0.5f, 2.0f);
    input.curve_start = source.point({-0.3f, 0.1f});
    input.target_root = random_vector(rng, 1.0f);
    input.target_effector = input.target_root + random_vector(rng, 0.5f);
    const Placement placement = make_placement(input);
    const GridMapping mapping = make_character_mapping(source, source_grid, placement);
    expect_near(map_point(mapping, input.curve_start), input.target_effector, 1e-5f);
    for (int k = 0; k < 30; ++k) {
      const glm::vec3 p = source.origin + random_vector(rng, 0.6f);
      expect_near(map_point(mapping, p), placement.apply(p), 2e-5f);
    }
  }
}

TEST(GridMappingTest, ThreeCasesOnAPlaneMatchHandComputedPoints) {
  // Source: the XY plane, 2 columns × 1 row over [0, 2] × [0, 1]. Target: cells 3 wide and 4
  // high over [10, 16] × [5, 9] on the plane through (1, 2, 3) with u = +Z and v = +X (normal
  // +Y), so chart (U, V) is the point (1 + V, 2, 3 + U); heights double.
  const MotionSurface source = plane(glm::vec3(0.0f));
  MotionSurface target = plane({1, 2, 3});
  target.u_axis = {0, 0, 1};
  target.v_axis = {1, 0, 0};
  const GridMapping mapping(source, grid(2, 1, 0, 2, 0, 1), target, grid(2, 1, 10, 16, 5, 9), 2.0f);
  struct Case {
    glm::vec3 source;
    glm::vec3 target;
    MappingCase mapping_case;
  };
  const std::vector<Case> cases{
      {{1, 0, 0}, {6, 2, 16}, MappingCase::Node},           // (a) node (1, 0) -> (13, 5)
      {{2, 1, 0}, {10, 2, 19}, MappingCase::Node},          // (a) corner (2, 1) -> (16, 9)
      {{1.0000005f, 0, 0}, {6, 2, 16}, MappingCase::Node},  // within the tolerance: snapped
      {{0.5f, 0, 0}, {6, 2, 14.5f}, MappingCase::GridLine}, // (b) u-line v = 0: a/b = 1/2
      {{1, 0.25f, 0}, {7, 2, 16}, MappingCase::GridLine},   // (b) v-line u = 1: a/b = 1/4
      {{0.25f, 0.5f, 0.1f}, {8, 2.2f, 13.75f}, MappingCase::Cell},  // (c) (0.25, 0.5) -> (10.75, 7)
      {{1.5f, 0.75f, 0}, {9, 2, 17.5f}, MappingCase::Cell},         // (c) (1.5, 0.75) -> (14.5, 8)
      {{1.00005f, 0.5f, 0}, {8, 2, 16}, MappingCase::GridLine},     // half the tolerance off: snapped
      {{1.0002f, 0.5f, 0}, {8, 2, 16.0006f}, MappingCase::Cell},    // twice it: just inside the right cell
      {{-0.5f, 0.5f, 0}, {8, 2, 11.5f}, MappingCase::Cell},         // extrapolated left
      {{2.5f, 1.5f, 0}, {12, 2, 20.5f}, MappingCase::Cell},         // extrapolated beyond a corner
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(testing::Message() << c.source.x << ", " << c.source.y);
    const MappedPoint mapped = map_point_traced(mapping, c.source);
    EXPECT_EQ(mapped.mapping_case, c.mapping_case);
    expect_near(mapped.position, c.target, 5e-6f);
  }
}

TEST(GridMappingTest, ThreeCasesOnASphereMatchHandComputedPoints) {
  // Source: unit sphere, 4 × 4 cells of 0.2 over [-0.4, 0.4]². Target: radius 2, cells of 0.2
  // over [0.1, 0.9] × [-0.2, 0.6]. Both with w = +Z, u = +X, v = +Y, so chart (U, V) on the
  // target is 2 · (cos φ sin λ, sin φ, cos φ cos λ) with λ = U / 2, φ = V / 2.
  const MotionSurface source = sphere(glm::vec3(0.0f), 1.0f);
  const MotionSurface target = sphere(glm::vec3(0.0f), 2.0f);
  const GridMapping mapping(source, grid(4, 4, -0.4f, 0.4f, -0.4f, 0.4f), target,
                            grid(4, 4, 0.1f, 0.9f, -0.2f, 0.6f));
  auto on_target = [](float u, float v) {
    const float lambda = u / 2, phi = v / 2;
    return 2.0f * glm::vec3(std::cos(phi) * std::sin(lambda), std::sin(phi), std::cos(phi) * std::cos(lambda));
  };
  struct Case {
    glm::vec2 source_uv;
    glm::vec3 target;
    MappingCase mapping_case;
  };
  const std::vector<Case> cases{
      {{0.2f, 0.2f}, on_target(0.7f, 0.4f), MappingCase::Node},       // node (3, 3)
      {{0.1f, 0.2f}, on_target(0.6f, 0.4f), MappingCase::GridLine},   // u-line of row 3, a/b = 1/2
      {{-0.2f, -0.35f}, on_target(0.3f, -0.15f), MappingCase::GridLine},  // v-line of column 1
      {{0.05f, -0.1f}, on_target(0.55f, 0.1f), MappingCase::Cell},    // cell (2, 1) at (1/4, 1/2)
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(testing::Message() << c.source_uv.x << ", " << c.source_uv.y);
    const MappedPoint mapped = map_point_traced(mapping, source.point(c.source_uv));
    EXPECT_EQ(mapped.mapping_case, c.mapping_case);
    expect_near(mapped.position, c.target, 2e-6f);
  }
}

TEST(GridMappingTest, ArcLengthRatiosAreKeptOnSpheres) {
  for (std::uint32_t seed = 1; seed <= 8; ++seed) {
    std::mt19937 rng(seed);
    const float rs = uniform(rng, 0.4f, 1.0f), rt = uniform(rng, 0.4f, 1.5f);
    const MotionSurface source = sphere(random_vector(rng, 1.0f), rs, random_rotation(rng));
    const MotionSurface target = sphere(random_vector(rng, 1.0f), rt, random_rotation(rng));
    const SourceGrid source_grid = grid(5, 4, -0.6f * rs, 0.5f * rs, -0.5f * rs, 0.6f * rs);
    const SourceGrid target_grid = grid(5, 4, -0.2f * rt, 0.9f * rt, 0.1f * rt, 0.9f * rt);
    const GridMapping mapping(source, source_grid, target, target_grid);
    const glm::vec3 vs = source.v_axis, vt = target.v_axis;
    for (int column = 0; column < 5; ++column) {
      for (int row = 0; row < 4; ++row) {
        const glm::vec3 p0 = source.point(grid_node(source_grid, column, row));
        const glm::vec3 p_u = source.point(grid_node(source_grid, column + 1, row));
        const glm::vec3 p_v = source.point(grid_node(source_grid, column, row + 1));
        const glm::vec3 t0 = map_point(mapping, p0);
        const glm::vec3 t_u = map_point(mapping, p_u);
        const glm::vec3 t_v = map_point(mapping, p_v);
        // The source circle of latitude through p0 and its centre, likewise on the target.
        const glm::vec3 cs = source.center + glm::dot(p0 - source.center, vs) * vs;
        const glm::vec3 ct = target.center + glm::dot(t0 - target.center, vt) * vt;
        for (const float t : {0.1f, 0.37f, 0.5f, 0.9f}) {
          SCOPED_TRACE(testing::Message() << seed << " " << column << " " << row << " t = " << t);
          // Along the u grid line: a point at arc fraction t, built by turning about v_axis.
          const glm::vec3 q_u = cs + rotate(p0 - cs, vs, t * angle(p0 - cs, p_u - cs));
          const glm::vec3 m_u = map_point(mapping, q_u);
          EXPECT_NEAR(glm::dot(m_u - target.center, vt), glm::dot(t0 - target.center, vt), 1e-5f);
          EXPECT_NEAR(angle(t0 - ct, m_u - ct), t * angle(t0 - ct, t_u - ct), 2e-5f);
          // Along the v grid line, a meridian (great circle) arc.
          const glm::vec3 axis = glm::cross(p0 - source.center, p_v - source.center);
          const glm::vec3 q_v =
              source.center + rotate(p0 - source.center, axis, t * angle(p0 - source.center, p_v - source.center));
          const glm::vec3 m_v = map_point(mapping, q_v);
          EXPECT_NEAR(glm::length(m_v - target.center), rt, 1e-5f);
          EXPECT_NEAR(angle(t0 - target.center, m_v - target.center),
                      t * angle(t0 - target.center, t_v - target.center), 2e-5f);
        }
      }
    }
  }
}

TEST(GridMappingTest, IsoArcLengthMatchesAFinePolyline) {
  const MotionSurface shell = sphere({0.1f, 0.2f, 0.3f}, 0.7f, glm::mat3_cast(glm::angleAxis(0.4f, glm::vec3(1, 0, 0))));
  auto polyline = [&](glm::vec2 from, glm::vec2 to) {
    double length = 0.0;
    constexpr int kSteps = 4000;
    for (int k = 0; k < kSteps; ++k) {
      const glm::vec2 a = from + (to - from) * (static_cast<float>(k) / kSteps);
      const glm::vec2 b = from + (to - from) * (static_cast<float>(k + 1) / kSteps);
      length += glm::length(shell.point(b) - shell.point(a));
    }
    return length;
  };
  EXPECT_NEAR(iso_arc_length(shell, {-0.3f, 0.4f}, {0.5f, 0.4f}), polyline({-0.3f, 0.4f}, {0.5f, 0.4f}), 1e-5);
  EXPECT_NEAR(iso_arc_length(shell, {0.2f, -0.5f}, {0.2f, 0.6f}), polyline({0.2f, -0.5f}, {0.2f, 0.6f}), 1e-5);
  EXPECT_NEAR(iso_arc_length(shell, {0.5f, 0.4f}, {-0.3f, 0.4f}), 0.8f * std::cos(0.4f / 0.7f), 1e-6f);
  // The u-then-v path.
  EXPECT_NEAR(iso_arc_length(shell, {0.0f, 0.3f}, {0.4f, -0.1f}), 0.4f * std::cos(0.3f / 0.7f) + 0.4f, 1e-6f);
  EXPECT_NEAR(iso_arc_length(plane(glm::vec3(0.0f)), {0, 0}, {-3, 4}), 7.0f, 1e-6f);
}

TEST(GridMappingTest, MappingIsContinuousAcrossCellEdges) {
  std::mt19937 rng(21);
  const MotionSurface source = sphere({0, 0, 0}, 0.6f, random_rotation(rng));
  const MotionSurface target = sphere({1, 0, 0}, 1.1f, random_rotation(rng));
  const SourceGrid source_grid = grid(6, 5, -0.3f, 0.3f, -0.25f, 0.3f);
  const SourceGrid target_grid = grid(6, 5, -0.2f, 0.9f, -0.4f, 0.2f);
  const GridMapping mapping(source, source_grid, target, target_grid);
  const glm::vec2 source_cell(0.1f, 0.11f);
  const float stretch = std::max((1.1f / 6) / source_cell.x, (0.6f / 5) / source_cell.y);
  for (int line = 1; line < 6; ++line) {
    for (int k = 0; k < 20; ++k) {
      const float eps = 1e-3f * source_cell.x;
      // Across a v-line (u = u_line), and across a u-line (v = v_row) for the rows.
      const glm::vec2 on_v_line(grid_node(source_grid, line, 0).x, uniform(rng, -0.25f, 0.3f));
      const glm::vec3 edge = map_point(mapping, source.point(on_v_line));
      const glm::vec3 left = map_point(mapping, source.point(on_v_line - glm::vec2(eps, 0)));
      const glm::vec3 right = map_point(mapping, source.point(on_v_line + glm::vec2(eps, 0)));
      EXPECT_LE(glm::length(right - left), 2.0f * eps * stretch * 1.01f + 1e-6f);
      EXPECT_LE(glm::length(edge - left), eps * stretch * 1.01f + 1e-6f);
      if (line < 5) {
        const glm::vec2 on_u_line(uniform(rng, -0.3f, 0.3f), grid_node(source_grid, 0, line).y);
        const glm::vec3 below = map_point(mapping, source.point(on_u_line - glm::vec2(0, eps)));
        const glm::vec3 above = map_point(mapping, source.point(on_u_line + glm::vec2(0, eps)));
        EXPECT_LE(glm::length(above - below), 2.0f * eps * stretch * 1.01f + 1e-6f);
      }
    }
  }
  // Around a node, from all four cells.
  const glm::vec2 node = grid_node(source_grid, 3, 2);
  const glm::vec3 at_node = map_point(mapping, source.point(node));
  for (const glm::vec2& d : {glm::vec2(1, 1), glm::vec2(-1, 1), glm::vec2(1, -1), glm::vec2(-1, -1)})
    EXPECT_LE(glm::length(map_point(mapping, source.point(node + 1e-4f * d)) - at_node), 3e-4f * stretch);
}

TEST(GridMappingTest, MappingCommutesWithRigidMotionsOfBothSurfaces) {
  std::mt19937 rng(8);
  const std::vector<std::pair<MotionSurface, MotionSurface>> pairs{
      {sphere({0.1f, 0.2f, 0.0f}, 0.5f), sphere({-0.3f, 0.0f, 0.4f}, 0.9f, random_rotation(rng))},
      {plane({0.0f, 0.3f, 0.1f}), sphere({0.2f, 0.0f, 0.0f}, 0.8f, random_rotation(rng))},
      {sphere({0.0f, 0.0f, 0.0f}, 0.7f, random_rotation(rng)), plane({1.0f, 0.0f, 0.0f}, random_rotation(rng))}};
  const SourceGrid source_grid = grid(4, 3, -0.3f, 0.3f, -0.2f, 0.25f);
  const SourceGrid target_grid = grid(4, 3, -0.5f, 0.4f, 0.0f, 0.5f);
  for (const auto& [source, target] : pairs) {
    const GridMapping mapping(source, source_grid, target, target_grid, 1.5f);
    for (int trial = 0; trial < 5; ++trial) {
      const glm::mat3 rotation = random_rotation(rng);
      const glm::vec3 translation = random_vector(rng, 2.0f);
      const GridMapping moved_mapping(moved(source, rotation, translation), source_grid,
                                      moved(target, rotation, translation), target_grid, 1.5f);
      for (int k = 0; k < 20; ++k) {
        const glm::vec2 uv(uniform(rng, -0.4f, 0.4f), uniform(rng, -0.3f, 0.35f));
        const glm::vec3 p = source.point(uv) + uniform(rng, -0.05f, 0.05f) * source.normal(uv);
        expect_near(map_point(moved_mapping, rotation * p + translation), rotation * map_point(mapping, p) + translation,
                    2e-5f);
      }
    }
  }
}

TEST(GridMappingTest, CharacterMappingOfASphereRotatesTheScaledShell) {
  const MotionSurface source = sphere(glm::vec3(0.0f), 0.5f);
  const SourceGrid source_grid = grid(8, 8, -0.3f, 0.3f, -0.3f, 0.3f);
  const glm::vec3 start = source.point({-0.2f, 0.1f});
  const std::vector<glm::vec3> effectors{
      glm::normalize(glm::vec3(0.2f, -0.9f, 0.3f)) * 0.8f,  // elsewhere, farther than 1.3 · 0.5
      -start * 1.3f,                                        // opposite the start
      1.3f * start,                                         // where uniform scaling puts it
      glm::vec3(0.0f)};                                     // at the root: no rotation
  std::mt19937 rng(4);
  for (const glm::vec3& effector : effectors) {
    SCOPED_TRACE(testing::Message() << effector.x << ", " << effector.y << ", " << effector.z);
    PlacementInput input;
    input.ratio = 1.3f;
    input.curve_start = start;
    input.target_effector = effector;
    const Placement placement = make_placement(input);
    const GridMapping mapping = make_character_mapping(source, source_grid, placement);
    EXPECT_EQ(mapping.target().kind, SurfaceKind::Sphere);
    EXPECT_FLOAT_EQ(mapping.target().radius, 0.65f);
    const glm::vec3 mapped_start = map_point(mapping, start);
    EXPECT_NEAR(glm::length(mapped_start), 0.65f, 1e-5f);
    if (glm::length(effector) > 0.0f) {
      EXPECT_GT(glm::dot(glm::normalize(mapped_start), glm::normalize(effector)), 1.0f - 1e-6f);
    } else {
      expect_near(mapped_start, placement.scale(start), 1e-5f);
    }
    for (int k = 0; k < 20; ++k) {
      const glm::vec3 p = random_vector(rng, 0.6f), q = random_vector(rng, 0.6f);
      EXPECT_NEAR(glm::length(map_point(mapping, p)), 1.3f * glm::length(p), 1e-5f);
      EXPECT_NEAR(glm::length(map_point(mapping, p) - map_point(mapping, q)), 1.3f * glm::length(p - q), 2e-5f);
    }
  }
}

TEST(GridMappingTest, DegenerateAndFarPointsStayFinite) {
  const MotionSurface shell = sphere({0, 0, 0}, 0.5f);
  const SourceGrid g = grid(4, 4, -0.3f, 0.3f, -0.3f, 0.3f);
  const GridMapping mapping(shell, g, sphere({1, 0, 0}, 0.9f), grid(4, 4, 0.0f, 1.0f, 0.4f, 1.2f));
  const GridMapping flat(plane({0, 0, 0}), g, plane({0, 0, 1}), grid(4, 4, -1, 1, -1, 1), 2.0f);
  const std::vector<glm::vec3> points{{0, 0, 0}, {0, 0.5f, 0}, {0, -3, 0}, {0, 0, -0.5f}, {1e30f, -1e30f, 1e30f},
                                      {-3e37f, 0, 0}, {1e-38f, 0, 0}};
  for (const glm::vec3& p : points) {
    EXPECT_TRUE(finite(map_point(mapping, p)));
    EXPECT_TRUE(finite(map_point(flat, p)));
  }
}

TEST(GridMappingTest, MapPointsMatchesMapPoint) {
  const GridMapping mapping(sphere({0, 0, 0}, 0.5f), grid(3, 3, -0.2f, 0.2f, -0.2f, 0.2f), sphere({0, 1, 0}, 0.7f),
                            grid(3, 3, -0.3f, 0.3f, -0.1f, 0.5f));
  const std::vector<glm::vec3> in{{0.1f, 0.2f, 0.4f}, {0.0f, 0.0f, 0.5f}, {-0.1f, 0.0f, 0.45f}};
  std::vector<glm::vec3> out(3);
  map_points(mapping, in, out);
  for (std::size_t k = 0; k < in.size(); ++k) EXPECT_EQ(out[k], map_point(mapping, in[k]));
  std::vector<glm::vec3> short_out(2);
  EXPECT_THROW(map_points(mapping, in, short_out), InputError);
}

TEST(GridMappingTest, SourceGridBoundsTheCurveWithAMargin) {
  const MotionSurface flat = plane({0, 0, 0});
  const std::vector<glm::vec3> points{{-0.2f, 0.1f, 0}, {0.4f, 0.3f, 0.1f}, {0.1f, -0.1f, 0}};
  const SourceGrid g = fit_source_grid(flat, points, 6, 8, 0.1f);
  EXPECT_EQ(g.rows, 6);
  EXPECT_EQ(g.columns, 8);
  EXPECT_NEAR(g.u0, -0.26f, 1e-6f);
  EXPECT_NEAR(g.u1, 0.46f, 1e-6f);
  EXPECT_NEAR(g.v0, -0.16f, 1e-6f);
  EXPECT_NEAR(g.v1, 0.36f, 1e-6f);
  // A horizontal stroke gets a minimum height.
  const std::vector<glm::vec3> stroke{{0, 0.2f, 0}, {0.5f, 0.2f, 0}, {1, 0.2f, 0}};
  const SourceGrid thin = fit_source_grid(flat, stroke, 4, 4, 0.0f);
  EXPECT_NEAR(thin.v1 - thin.v0, kMinGridSide, 1e-7f);
  EXPECT_NEAR(0.5f * (thin.v0 + thin.v1), 0.2f, 1e-7f);
  EXPECT_THROW(fit_source_grid(flat, stroke, 0, 4), InputError);
  EXPECT_THROW(fit_source_grid(flat, stroke, 4, kMaxGridCells + 1), InputError);
  EXPECT_THROW(fit_source_grid(flat, stroke, 4, 4, -0.1f), InputError);
  EXPECT_THROW(fit_source_grid(flat, std::vector<glm::vec3>{}, 4, 4), InputError);
}

TEST(GridMappingTest, RejectsInconsistentInputNamingWhatIsWrong) {
  auto error_of = [](auto&& call) {
    try {
      call();
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  const MotionSurface flat = plane({0, 0, 0});
  const SourceGrid g = grid(4, 4, 0, 1, 0, 1);
  EXPECT_THAT(error_of([&] { (void)GridMapping(flat, g, flat, grid(4, 3, 0, 1, 0, 1)); }), HasSubstr("same M × N"));
  MotionSurface skewed = flat;
  skewed.v_axis = {0.5f, 1.0f, 0.0f};
  EXPECT_THAT(error_of([&] { (void)GridMapping(skewed, g, flat, g); }), HasSubstr("orthonormal"));
  EXPECT_THAT(error_of([&] { (void)GridMapping(flat, g, sphere({0, 0, 0}, 0.0f), g); }), HasSubstr("radius"));
  EXPECT_THAT(error_of([&] { (void)GridMapping(flat, g, flat, g, -1.0f); }), HasSubstr("height_scale"));
  EXPECT_THAT(error_of([&] { validate_grid(grid(4, 4, 1, 1, 0, 1), "scene.grid"); }), HasSubstr("scene.grid: expected finite u0 < u1"));
  EXPECT_THAT(error_of([&] { validate_grid(grid(4, 0, 0, 1, 0, 1), "g"); }), HasSubstr("g: rows"));
  EXPECT_THAT(error_of([&] { validate_grid(grid(4, 4, 0, 1, 0, std::numeric_limits<float>::quiet_NaN()), "g"); }),
              HasSubstr("v0 < v1"));
  EXPECT_THAT(error_of([&] { validate_grid(grid(1024, 4, 1e4f, 1e4f + 0.5f, 0, 1), "g"); }), HasSubstr("too small"));
  Placement bad;
  bad.ratio = 0.0f;
  EXPECT_THAT(error_of([&] { build_target_surface(flat, g, bad); }), HasSubstr("ratio"));
}

}  // namespace
}  // namespace crowd::retarget
