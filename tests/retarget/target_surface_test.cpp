// Target surfaces that are not scaled copies of the source (retarget/method/target_surface.h), and the
// grid mapping onto them doing the paper's three cases for real (III.C): a node onto its node,
// a/b = a1/b1 along a grid line (arc length on a sphere), and the B, E, B1, E1, v0 construction
// inside a cell, held to independent computations on random non-similar grids.
#include "retarget/method/target_surface.h"

#include <cmath>
#include <cstdint>
#include <numbers>
#include <random>
#include <vector>

#include <gmock/gmock.h>
#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#include "retarget/method/curve_mirror.h"
#include "retarget/scene/input_error.h"
#include "tests/retarget/random_geometry.h"

namespace crowd::retarget {
namespace {

using test::expect_near;
using test::random_rotation;
using test::random_vector;
using test::uniform;
using ::testing::HasSubstr;
using ::testing::ThrowsMessage;

constexpr float kPi = std::numbers::pi_v<float>;

using test::chart_grid;

MotionSurface random_plane(std::mt19937& rng) {
  const glm::mat3 r = random_rotation(rng);
  MotionSurface s;
  s.origin = random_vector(rng, 1.0f);
  s.u_axis = r * glm::vec3(1, 0, 0);
  s.v_axis = r * glm::vec3(0, 1, 0);
  return s;
}

MotionSurface random_sphere(std::mt19937& rng) {
  MotionSurface s = random_plane(rng);
  s.kind = SurfaceKind::Sphere;
  s.center = random_vector(rng, 1.0f);
  s.radius = uniform(rng, 0.3f, 1.5f);
  return s;
}

// A random rectangle grid with its own cells and aspect: `columns` × `rows` over a box whose
// sides are drawn independently (on a sphere, within ±60° of the chart's equator).
SourceGrid random_grid(std::mt19937& rng, int columns, int rows, const MotionSurface& surface) {
  const float scale = surface.kind == SurfaceKind::Sphere ? surface.radius : 1.0f;
  const float u0 = uniform(rng, -0.8f, 0.2f) * scale, v0 = uniform(rng, -0.9f, 0.1f) * scale;
  const float width = uniform(rng, 0.2f, 0.8f) * scale, height = uniform(rng, 0.2f, 0.8f) * scale;
  return chart_grid(columns, rows, u0, u0 + width, v0, v0 + height);
}

// The target point of chart fraction (fu, fv) of a grid, computed without the mapping: a plane's
// rectangle corner plus its sides, or a sphere's direction from longitude and latitude.
glm::vec3 independent_point(const MotionSurface& target, const SourceGrid& grid, float fu, float fv) {
  const double u = grid.u0 + static_cast<double>(fu) * (grid.u1 - grid.u0);
  const double v = grid.v0 + static_cast<double>(fv) * (grid.v1 - grid.v0);
  if (target.kind == SurfaceKind::Plane)
    return glm::vec3(glm::dvec3(target.origin) + u * glm::dvec3(target.u_axis) + v * glm::dvec3(target.v_axis));
  const double longitude = u / target.radius, latitude = v / target.radius;
  const glm::dvec3 w = glm::cross(glm::dvec3(target.u_axis), glm::dvec3(target.v_axis));
  const glm::dvec3 direction = std::cos(latitude) * (std::cos(longitude) * w + std::sin(longitude) * glm::dvec3(target.u_axis)) +
                               std::sin(latitude) * glm::dvec3(target.v_axis);
  return glm::vec3(glm::dvec3(target.center) + static_cast<double>(target.radius) * direction);
}

// A source point at chart fraction (fu, fv) of its grid, on the source surface.
glm::vec3 source_point(const MotionSurface& source, const SourceGrid& grid, float fu, float fv) {
  return source.point({grid.u0 + fu * (grid.u1 - grid.u0), grid.v0 + fv * (grid.v1 - grid.v0)});
}

struct Problem {
  MotionSurface source, target;
  SourceGrid source_grid, target_grid;
};

// Random problems: every pairing of plane and sphere, random cells, random non-similar boxes.
std::vector<Problem> random_problems(std::uint32_t seed, int count) {
  std::mt19937 rng(seed);
  std::vector<Problem> problems;
  for (int i = 0; i < count; ++i) {
    Problem p;
    p.source = i % 2 == 0 ? random_plane(rng) : random_sphere(rng);
    p.target = (i / 2) % 2 == 0 ? random_plane(rng) : random_sphere(rng);
    const int columns = 1 + static_cast<int>(rng() % 9), rows = 1 + static_cast<int>(rng() % 9);
    p.source_grid = random_grid(rng, columns, rows, p.source);
    p.target_grid = random_grid(rng, columns, rows, p.target);
    problems.push_back(p);
  }
  return problems;
}

TEST(TargetMapping, NodesGoToTheirNodesOnNonSimilarGrids) {
  for (const Problem& p : random_problems(1, 40)) {
    const GridMapping mapping(p.source, p.source_grid, p.target, p.target_grid);
    for (int i = 0; i <= p.source_grid.columns; ++i) {
      for (int j = 0; j <= p.source_grid.rows; ++j) {
        const float fu = float(i) / float(p.source_grid.columns), fv = float(j) / float(p.source_grid.rows);
        const MappedPoint mapped = map_point_traced(mapping, source_point(p.source, p.source_grid, fu, fv));
        EXPECT_EQ(mapped.mapping_case, MappingCase::Node) << i << ", " << j;
        expect_near(mapped.position, independent_point(p.target, p.target_grid, fu, fv), 2e-5f);
      }
    }
  }
}

TEST(TargetMapping, GridLineRatiosAreKeptInArcLength) {
  // A point at a/b of a source grid line lands at a1/b1 = a/b of the target's line: measured
  // along a plane's segment, a sphere's meridian or its circle of latitude alike, as the angle
  // (arc length over radius) between the line's nodes and the image.
  std::mt19937 rng(2);
  for (const Problem& p : random_problems(2, 40)) {
    const GridMapping mapping(p.source, p.source_grid, p.target, p.target_grid);
    for (int k = 0; k < 20; ++k) {
      const bool along_u = k % 2 == 0;
      const int line = static_cast<int>(rng() % static_cast<std::uint32_t>((along_u ? p.source_grid.rows : p.source_grid.columns) + 1));
      const int cells = along_u ? p.source_grid.columns : p.source_grid.rows;
      const int cell = static_cast<int>(rng() % static_cast<std::uint32_t>(cells));
      const float ratio = uniform(rng, 0.05f, 0.95f);
      const float along = (float(cell) + ratio) / float(cells);
      const float across = float(line) / float(along_u ? p.source_grid.rows : p.source_grid.columns);
      const float fu = along_u ? along : across, fv = along_u ? across : along;
      const MappedPoint mapped = map_point_traced(mapping, source_point(p.source, p.source_grid, fu, fv));
      EXPECT_EQ(mapped.mapping_case, MappingCase::GridLine);
      // The target line's nodes either side, and the arc from the first to the image.
      const float f0 = float(cell) / float(cells), f1 = float(cell + 1) / float(cells);
      const glm::vec3 a1 = independent_point(p.target, p.target_grid, along_u ? f0 : fu, along_u ? fv : f0);
      const glm::vec3 b1 = independent_point(p.target, p.target_grid, along_u ? f1 : fu, along_u ? fv : f1);
      double measured;
      if (p.target.kind == SurfaceKind::Plane) {
        measured = glm::length(glm::dvec3(mapped.position - a1)) / glm::length(glm::dvec3(b1 - a1));
      } else if (along_u) {
        // Along a circle of latitude: the angle about the chart's pole axis.
        const glm::dvec3 pole(p.target.v_axis), c(p.target.center);
        const auto around = [&](glm::vec3 q) {
          const glm::dvec3 d = glm::dvec3(q) - c;
          return d - pole * glm::dot(d, pole);
        };
        const auto angle = [](glm::dvec3 x, glm::dvec3 y) { return std::atan2(glm::length(glm::cross(x, y)), glm::dot(x, y)); };
        measured = angle(around(a1), around(mapped.position)) / angle(around(a1), around(b1));
      } else {
        const glm::dvec3 c(p.target.center);
        const auto angle = [&](glm::vec3 x, glm::vec3 y) {
          const glm::dvec3 dx = glm::dvec3(x) - c, dy = glm::dvec3(y) - c;
          return std::atan2(glm::length(glm::cross(dx, dy)), glm::dot(dx, dy));
        };
        measured = angle(a1, mapped.position) / angle(a1, b1);
      }
      EXPECT_NEAR(measured, ratio, 1e-5) << (along_u ? "u-line" : "v-line");
    }
  }
}

TEST(TargetMapping, PointsInsideACellArePlacedByTheCellConstruction) {
  std::mt19937 rng(3);
  for (const Problem& p : random_problems(3, 40)) {
    const GridMapping mapping(p.source, p.source_grid, p.target, p.target_grid, 0.0f);
    for (int k = 0; k < 25; ++k) {
      const float fu = uniform(rng, 0.01f, 0.99f), fv = uniform(rng, 0.01f, 0.99f);
      const MappedPoint mapped = map_point_traced(mapping, source_point(p.source, p.source_grid, fu, fv));
      EXPECT_EQ(mapped.mapping_case, MappingCase::Cell);
      expect_near(mapped.position, independent_point(p.target, p.target_grid, fu, fv), 3e-5f);
    }
  }
}

TEST(TargetMapping, AGridThatDiffersOnlyByScaleReproducesTheScaledMapping) {
  // The scaled target (today's behaviour) against the same plane given as a patch of its own:
  // the placed source plane, its grid scaled by the ratio. Both map every point alike.
  std::mt19937 rng(4);
  for (int trial = 0; trial < 10; ++trial) {
    VectorCurve curve;
    curve.surface = random_plane(rng);
    curve.grid = random_grid(rng, 3 + trial % 5, 2 + trial % 4, curve.surface);
    curve.vertices = {{curve.surface.point({0.1f, 0.05f}), 0.0f, false, 0}};
    PlacementInput input;
    input.ratio = uniform(rng, 0.5f, 2.0f);
    input.curve_start = curve.vertices.front().position;
    input.target_effector = input.ratio * input.curve_start;
    TargetContext context;
    context.curve = &curve;
    context.placement = make_placement(input);
    const GridMapping scaled = make_target_mapping(TargetSpec{}, context);
    MotionSurface patch = curve.surface;
    patch.origin = context.placement.apply(curve.surface.origin);
    SourceGrid grid = curve.grid;
    for (float* x : {&grid.u0, &grid.u1, &grid.v0, &grid.v1}) *x *= input.ratio;
    const GridMapping same(curve.surface, curve.grid, patch, grid, input.ratio);
    for (int k = 0; k < 30; ++k) {
      const glm::vec3 q = curve.surface.origin + random_vector(rng, 0.5f);
      expect_near(map_point(same, q), map_point(scaled, q), 2e-5f);
      expect_near(map_point(same, q), context.placement.apply(q), 3e-5f);
    }
  }
}

TargetContext context_for(const VectorCurve& curve, glm::vec3 chain_root = glm::vec3(0.0f)) {
  TargetContext context;
  context.curve = &curve;
  context.chain_root = chain_root;
  context.max_reach = 0.5f;
  return context;
}

// A 2D curve whose source grid is the XY square [-0.1, 0.1]².
VectorCurve square_source(int cells) {
  VectorCurve curve;
  curve.vertices = {{{0.0f, 0.0f, 0.0f}, 0.0f, false, 0}};
  curve.grid = chart_grid(cells, cells, -0.1f, 0.1f, -0.1f, 0.1f);
  return curve;
}

TEST(TargetSurface, APlanePatchInFrontOfTheCharacterIsItsRectangle) {
  // A wall in front of a character facing +Z: normal +Z, up +Y, so u = up × normal = +X.
  const VectorCurve curve = square_source(4);
  TargetSpec spec;
  spec.kind = TargetKind::Plane;
  spec.plane = {{0.2f, 1.2f, 0.4f}, {0, 0, 1}, {0, 0.3f, 0}, {0.6f, 0.3f}};
  spec.rows = 3;
  spec.columns = 5;
  const glm::vec3 root(0.18f, 1.42f, -0.01f);
  const GridMapping mapping = make_target_mapping(spec, context_for(curve, root));
  EXPECT_EQ(mapping.source_grid().columns, 5);  // the source region meshed with the target's cells
  EXPECT_EQ(mapping.source_grid().rows, 3);
  EXPECT_EQ(mapping.target_grid().columns, 5);
  // The source square's corners go to the rectangle's (chain-root frame: minus the root).
  expect_near(map_point(mapping, {-0.1f, -0.1f, 0}), glm::vec3(-0.1f, 1.05f, 0.4f) - root, 1e-6f);
  expect_near(map_point(mapping, {0.1f, 0.1f, 0}), glm::vec3(0.5f, 1.35f, 0.4f) - root, 1e-6f);
  expect_near(map_point(mapping, {0.0f, 0.0f, 0}), glm::vec3(0.2f, 1.2f, 0.4f) - root, 1e-6f);
  // 1/4 across and 3/4 up: a quarter of the 0.6 m width and three quarters of the height.
  expect_near(map_point(mapping, {-0.05f, 0.05f, 0}), glm::vec3(0.05f, 1.275f, 0.4f) - root, 1e-6f);
}

TEST(TargetSurface, AWorldPatchIsTheSameForEveryCharacterWhereverItStands) {
  const VectorCurve curve = square_source(2);
  TargetSpec spec;
  spec.kind = TargetKind::Plane;
  spec.frame = TargetFrame::World;
  spec.plane = {{1.0f, 1.5f, 2.0f}, {0, 0, -1}, {0, 1, 0}, {0.4f, 0.4f}};
  std::mt19937 rng(6);
  for (int trial = 0; trial < 5; ++trial) {
    TargetContext context = context_for(curve, random_vector(rng, 0.3f) + glm::vec3(0, 1.4f, 0));
    context.character = {random_vector(rng, 3.0f) * glm::vec3(1, 0, 1), uniform(rng, -kPi, kPi)};
    const GridMapping mapping = make_target_mapping(spec, context);
    // Back to the world: the character's frame (yaw, position) of the chain-root frame.
    const auto to_world = [&](glm::vec3 q) {
      const glm::vec3 p = q + context.chain_root;
      const float c = std::cos(context.character.yaw), s = std::sin(context.character.yaw);
      return context.character.position + glm::vec3(c * p.x + s * p.z, p.y, -s * p.x + c * p.z);
    };
    expect_near(to_world(map_point(mapping, {0, 0, 0})), glm::vec3(1.0f, 1.5f, 2.0f), 1e-5f);
    // u = up × normal = −X for a normal −Z: the source's +u corner lands at x = 1 − 0.2.
    expect_near(to_world(map_point(mapping, {0.1f, 0.1f, 0})), glm::vec3(0.8f, 1.7f, 2.0f), 1e-5f);
  }
}

TEST(TargetSurface, ASphereAboutTheChainRootTakesItsRadiusFromTheReach) {
  const VectorCurve curve = square_source(2);
  TargetSpec spec;
  spec.kind = TargetKind::Sphere;
  spec.sphere.about_chain_root = true;
  spec.sphere.radius_of_reach = 0.8f;
  spec.sphere.longitude = {-0.5f, 0.5f};
  spec.sphere.latitude = {-0.25f, 0.25f};
  const GridMapping mapping = make_target_mapping(spec, context_for(curve, {0.3f, 1.4f, 0.0f}));
  EXPECT_EQ(mapping.target().kind, SurfaceKind::Sphere);
  EXPECT_FLOAT_EQ(mapping.target().radius, 0.4f);  // 0.8 of the 0.5 m reach
  EXPECT_EQ(mapping.target().center, glm::vec3(0.0f));
  // The middle of the source goes to longitude 0, latitude 0: straight along `zero` (+Z).
  expect_near(map_point(mapping, {0, 0, 0}), glm::vec3(0, 0, 0.4f), 1e-6f);
  // Its +u, +v corner to longitude 0.5 rad toward +X, latitude 0.25 rad up.
  expect_near(map_point(mapping, {0.1f, 0.1f, 0}),
              0.4f * glm::vec3(std::cos(0.25f) * std::sin(0.5f), std::sin(0.25f), std::cos(0.25f) * std::cos(0.5f)),
              1e-6f);
}

TEST(TargetSurface, AMirrorChainMapsTheMirroredCurveOntoTheMirroredPatch) {
  VectorCurve curve = square_source(3);
  curve.surface.origin = glm::vec3(0.05f, 0.0f, 0.0f);
  const VectorCurve mirrored = mirror_vector_curve(curve);
  std::mt19937 rng(7);
  for (const TargetKind kind : {TargetKind::Plane, TargetKind::Sphere}) {
    TargetSpec spec;
    spec.kind = kind;
    spec.plane = {{0.25f, 1.2f, 0.4f}, glm::normalize(glm::vec3(0.3f, 0, 1)), {0, 1, 0.2f}, {0.5f, 0.3f}};
    spec.sphere.center = {0.3f, 1.3f, 0.5f};
    spec.sphere.radius = 0.3f;
    const glm::vec3 root(0.18f, 1.42f, 0.0f);
    const GridMapping left = make_target_mapping(spec, context_for(curve, root));
    TargetContext right_context = context_for(mirrored, mirror_x(root));
    right_context.mirrored = true;
    const GridMapping right = make_target_mapping(spec, right_context);
    for (int k = 0; k < 20; ++k) {
      const glm::vec3 q = curve.surface.point({uniform(rng, -0.1f, 0.1f), uniform(rng, -0.1f, 0.1f)});
      expect_near(map_point(right, mirror_x(q)) + mirror_x(root), mirror_x(map_point(left, q) + root), 1e-5f);
    }
  }
}

TEST(TargetSurface, PatchesThatCannotBeBuiltAreRefusedByField) {
  const VectorCurve curve = square_source(2);
  TargetSpec plane;
  plane.kind = TargetKind::Plane;
  plane.plane.size = {0.0f, 0.2f};
  EXPECT_THAT([&] { (void)make_target_mapping(plane, context_for(curve)); },
              ThrowsMessage<InputError>(HasSubstr("size: expected a width and a height > 0 m")));
  plane.plane.size = {0.2f, 0.2f};
  plane.plane.up = plane.plane.normal;
  EXPECT_THAT([&] { (void)make_target_mapping(plane, context_for(curve)); },
              ThrowsMessage<InputError>(HasSubstr("up: expected a direction not along the patch's normal")));
  TargetSpec sphere;
  sphere.kind = TargetKind::Sphere;
  sphere.sphere.radius = 0.2f;
  sphere.sphere.latitude = {-0.5f, kPi / 2};
  EXPECT_THAT([&] { (void)make_target_mapping(sphere, context_for(curve)); },
              ThrowsMessage<InputError>(HasSubstr("latitude_deg")));
  sphere.sphere.latitude = {-0.5f, 0.5f};
  sphere.rows = 2000;
  EXPECT_THAT([&] { (void)make_target_mapping(sphere, context_for(curve)); },
              ThrowsMessage<InputError>(HasSubstr("target cells: rows")));
}

}  // namespace
}  // namespace crowd::retarget
