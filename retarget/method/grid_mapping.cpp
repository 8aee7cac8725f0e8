// Grid mapping (paper III.C): grids, the target surface of a character, and the per-point
// kernel that follows the paper's three cases. grid_mapping.h states the decisions; here are
// the reasons for the details.
#include "retarget/method/grid_mapping.h"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <string>

#include <glm/geometric.hpp>

#include "retarget/method/finite.h"
#include "retarget/scene/input_error.h"

namespace crowd::retarget {
namespace {

using DVec3 = glm::dvec3;

// Axes count as orthonormal within this: JSON round trips and rotations in float leave ~1e-7.
constexpr float kAxisTolerance = 1e-3f;
// Directions shorter than this (after normalising inputs) are treated as absent or parallel.
constexpr double kDirectionEpsilon = 1e-9;
// The smallest cell, relative to the chart coordinates' magnitude: ~1000 float steps per cell.
constexpr float kMinCellResolution = 1e-4f;

void validate_surface(const MotionSurface& surface, const std::string& where) {
  if (!finite(surface.origin) || !finite(surface.center) || !std::isfinite(surface.radius) ||
      !finite(surface.u_axis) || !finite(surface.v_axis))
    throw InputError(where + ": expected finite origin, center, radius and axes");
  const float u_length = glm::length(surface.u_axis);
  const float v_length = glm::length(surface.v_axis);
  if (std::abs(u_length - 1.0f) > kAxisTolerance || std::abs(v_length - 1.0f) > kAxisTolerance ||
      std::abs(glm::dot(surface.u_axis, surface.v_axis)) > kAxisTolerance)
    throw InputError(where + ": expected orthonormal u_axis and v_axis (unit length and perpendicular within " +
                     std::to_string(kAxisTolerance) + ")");
  if (surface.kind == SurfaceKind::Sphere && !(surface.radius > 0.0f))
    throw InputError(where + ": sphere radius: expected > 0 m, got " + std::to_string(surface.radius));
}

// Signed distance of `p` from the surface along its normal (the radial direction on a sphere).
float signed_height(const MotionSurface& surface, glm::vec3 p) {
  if (surface.kind == SurfaceKind::Plane)
    return glm::dot(p - surface.origin, glm::cross(surface.u_axis, surface.v_axis));
  return static_cast<float>(glm::length(DVec3(p) - DVec3(surface.center)) - static_cast<double>(surface.radius));
}

// Every arc-length ratio the paper takes lies on one chart iso-line, where arc length is the
// parameter difference times a constant (grid_mapping.h), so the ratio is the parameter ratio:
// a/b for `at` between `from` and `to`, signed so that the border cells extrapolate.
float arc_ratio(float from, float to, float at) { return (at - from) / (to - from); }
// The point at arc-length ratio `ratio` from `from` towards `to` on one iso-line.
float at_arc_ratio(float from, float to, float ratio) { return from + ratio * (to - from); }

// Snaps a cell fraction within the tolerance of a cell border onto it; says whether it did.
bool snap_to_border(float& fraction) {
  if (std::abs(fraction) <= kOnGridLineTolerance) {
    fraction = 0.0f;
    return true;
  }
  if (std::abs(fraction - 1.0f) <= kOnGridLineTolerance) {
    fraction = 1.0f;
    return true;
  }
  return false;
}

// v rotated by the rotation about unit `axis` through the angle with cosine c and sine s
// (Rodrigues).
DVec3 rotate(DVec3 v, DVec3 axis, double c, double s) {
  return v * c + glm::cross(axis, v) * s + axis * glm::dot(axis, v) * (1.0 - c);
}

}  // namespace

void validate_grid(const SourceGrid& grid, const std::string& where) {
  if (grid.rows < 1 || grid.rows > kMaxGridCells)
    throw InputError(where + ": rows: expected an integer in [1, " + std::to_string(kMaxGridCells) + "], got " +
                     std::to_string(grid.rows));
  if (grid.columns < 1 || grid.columns > kMaxGridCells)
    throw InputError(where + ": columns: expected an integer in [1, " + std::to_string(kMaxGridCells) + "], got " +
                     std::to_string(grid.columns));
  if (!std::isfinite(grid.u0) || !std::isfinite(grid.u1) || !(grid.u0 < grid.u1))
    throw InputError(where + ": expected finite u0 < u1, got u0 = " + std::to_string(grid.u0) +
                     ", u1 = " + std::to_string(grid.u1));
  if (!std::isfinite(grid.v0) || !std::isfinite(grid.v1) || !(grid.v0 < grid.v1))
    throw InputError(where + ": expected finite v0 < v1, got v0 = " + std::to_string(grid.v0) +
                     ", v1 = " + std::to_string(grid.v1));
  // Each cell must span many float steps of its coordinates, or its corners would round
  // together and the in-cell ratios lose all precision.
  const glm::vec2 cell = cell_size(grid);
  const float magnitude = std::max({std::abs(grid.u0), std::abs(grid.u1), std::abs(grid.v0), std::abs(grid.v1)});
  if (!std::isfinite(cell.x) || !std::isfinite(cell.y) || std::min(cell.x, cell.y) < kMinCellResolution * magnitude)
    throw InputError(where + ": cells of " + std::to_string(cell.x) + " × " + std::to_string(cell.y) +
                     " m are too small for chart coordinates of " + std::to_string(magnitude) +
                     " m: expected at least " + std::to_string(kMinCellResolution) + " of them");
}

glm::vec2 cell_size(const SourceGrid& grid) {
  return {(grid.u1 - grid.u0) / static_cast<float>(grid.columns), (grid.v1 - grid.v0) / static_cast<float>(grid.rows)};
}

glm::vec2 grid_node(const SourceGrid& grid, int column, int row) {
  const glm::vec2 cell = cell_size(grid);
  return {grid.u0 + static_cast<float>(column) * cell.x, grid.v0 + static_cast<float>(row) * cell.y};
}

SourceGrid fit_source_grid(const MotionSurface& surface, std::span<const glm::vec3> points, int rows, int columns,
                           float margin) {
  if (points.empty()) throw InputError("source grid: expected at least one point");
  if (!std::isfinite(margin) || margin < 0.0f)
    throw InputError("source grid: margin: expected a finite number >= 0, got " + std::to_string(margin));
  glm::vec2 low(0.0f), high(0.0f);
  for (std::size_t i = 0; i < points.size(); ++i) {
    if (!finite(points[i]))
      throw InputError("source grid: points[" + std::to_string(i) + "]: expected finite coordinates");
    const glm::vec2 uv = surface.chart(points[i]);
    low = i == 0 ? uv : glm::min(low, uv);
    high = i == 0 ? uv : glm::max(high, uv);
  }
  const float grow = margin * std::max(high.x - low.x, high.y - low.y);
  low -= grow;
  high += grow;
  // A straight stroke has a zero-height box: widen it so the cells have a size to divide by.
  for (int axis = 0; axis < 2; ++axis) {
    if (high[axis] - low[axis] < kMinGridSide) {
      const float middle = 0.5f * (low[axis] + high[axis]);
      low[axis] = middle - 0.5f * kMinGridSide;
      high[axis] = middle + 0.5f * kMinGridSide;
    }
  }
  SourceGrid grid;
  grid.rows = rows;
  grid.columns = columns;
  grid.u0 = low.x;
  grid.u1 = high.x;
  grid.v0 = low.y;
  grid.v1 = high.y;
  validate_grid(grid, "source grid");
  return grid;
}

float iso_arc_length(const MotionSurface& surface, glm::vec2 from, glm::vec2 to) {
  const double du = std::abs(static_cast<double>(to.x) - from.x);
  const double dv = std::abs(static_cast<double>(to.y) - from.y);
  if (surface.kind == SurfaceKind::Plane || !(surface.radius > 0.0f)) return static_cast<float>(du + dv);
  // u = r·λ and v = r·φ: the circle of latitude φ has radius r·|cos φ|, so an arc Δλ on it is
  // r·|cos φ|·Δλ = |cos φ|·Δu; every meridian is a great circle, so a meridian arc is r·Δφ = Δv.
  const double latitude = from.y / static_cast<double>(surface.radius);
  return static_cast<float>(std::abs(std::cos(latitude)) * du + dv);
}

SurfaceGrid build_target_surface(const MotionSurface& source, const SourceGrid& source_grid,
                                 const Placement& placement) {
  validate_surface(source, "target surface: source surface");
  validate_grid(source_grid, "target surface: source grid");
  if (!std::isfinite(placement.ratio) || !(placement.ratio > 0.0f))
    throw InputError("target surface: placement ratio: expected a finite number > 0, got " +
                     std::to_string(placement.ratio));
  if (!finite(placement.standard_root) || !finite(placement.target_root) || !finite(placement.curve_start) ||
      !finite(placement.offset))
    throw InputError("target surface: placement: expected finite positions");
  const float ratio = placement.ratio;
  SurfaceGrid result;
  result.grid = source_grid;
  result.grid.u0 *= ratio;
  result.grid.u1 *= ratio;
  result.grid.v0 *= ratio;
  result.grid.v1 *= ratio;
  MotionSurface& target = result.surface;
  target = source;
  target.fit_residual = ratio * source.fit_residual;
  if (source.kind == SurfaceKind::Plane) {
    // Scaling and translating a plane keeps its axes; its chart scales with the ratio, so the
    // scaled grid covers the placed source region node for node.
    target.origin = placement.apply(source.origin);
  } else {
    target.center = placement.scale(source.center);
    target.radius = ratio * source.radius;
    // The smallest rotation about the centre taking the scaled start's direction onto the
    // effector's: it keeps the curve on the shell and undistorted, where the placement's
    // translation would lift it off. Antiparallel directions turn by π about the axis nearest
    // the chart's v_axis; a start or effector at the centre leaves the chart as it is.
    const DVec3 centre(target.center);
    const DVec3 from = DVec3(placement.scale(placement.curve_start)) - centre;
    const DVec3 to = DVec3(placement.target_start()) - centre;
    const double from_length = glm::length(from);
    const double to_length = glm::length(to);
    if (from_length > 0.0 && to_length > 0.0) {
      const DVec3 a = from / from_length;
      const DVec3 b = to / to_length;
      const DVec3 cross = glm::cross(a, b);
      const double sine = glm::length(cross);
      const double cosine = glm::dot(a, b);
      DVec3 axis(0.0);
      double c = 1.0, s = 0.0;
      if (sine > kDirectionEpsilon) {
        axis = cross / sine;
        c = cosine;
        s = sine;
      } else if (cosine < 0.0) {
        for (const DVec3& candidate : {DVec3(source.v_axis), DVec3(source.u_axis)}) {
          const DVec3 perpendicular = candidate - glm::dot(candidate, a) * a;
          if (glm::length(perpendicular) > 0.5) {
            axis = glm::normalize(perpendicular);
            break;
          }
        }
        c = -1.0;
        s = 0.0;
      }
      if (s != 0.0 || c != 1.0) {
        target.u_axis = glm::vec3(glm::normalize(rotate(DVec3(source.u_axis), axis, c, s)));
        target.v_axis = glm::vec3(glm::normalize(rotate(DVec3(source.v_axis), axis, c, s)));
      }
    }
  }
  return result;
}

GridMapping::GridMapping(const MotionSurface& source, const SourceGrid& source_grid, const MotionSurface& target,
                         const SourceGrid& target_grid, float height_scale)
    : source_(source),
      source_grid_(source_grid),
      target_(target),
      target_grid_(target_grid),
      height_scale_(height_scale) {
  validate_surface(source, "grid mapping: source surface");
  validate_surface(target, "grid mapping: target surface");
  validate_grid(source_grid, "grid mapping: source grid");
  validate_grid(target_grid, "grid mapping: target grid");
  if (source_grid.rows != target_grid.rows || source_grid.columns != target_grid.columns)
    throw InputError("grid mapping: the target grid has " + std::to_string(target_grid.columns) + " × " +
                     std::to_string(target_grid.rows) + " cells, the source grid " +
                     std::to_string(source_grid.columns) + " × " + std::to_string(source_grid.rows) +
                     ": expected the same M × N");
  if (!std::isfinite(height_scale) || height_scale < 0.0f)
    throw InputError("grid mapping: height_scale: expected a finite number >= 0, got " +
                     std::to_string(height_scale));
  source_origin_ = {source_grid.u0, source_grid.v0};
  source_cell_ = cell_size(source_grid);
  target_origin_ = {target_grid.u0, target_grid.v0};
  target_cell_ = cell_size(target_grid);
}

GridMapping make_character_mapping(const MotionSurface& source, const SourceGrid& source_grid,
                                   const Placement& placement) {
  const SurfaceGrid target = build_target_surface(source, source_grid, placement);
  return GridMapping(source, source_grid, target.surface, target.grid, placement.ratio);
}

MappedPoint map_point_traced(const GridMapping& m, glm::vec3 source_point) {
  const glm::vec2 o = m.source_.chart(source_point);  // O, in the source chart
  // The cell (i, j) holding O: columns along u, rows along v; outside the grid, the border cell.
  // Clamped in float before the integer conversion, so a far-away point cannot overflow it.
  const glm::vec2 cells = (o - m.source_origin_) / m.source_cell_;
  const float i = std::clamp(std::floor(cells.x), 0.0f, static_cast<float>(m.source_grid_.columns - 1));
  const float j = std::clamp(std::floor(cells.y), 0.0f, static_cast<float>(m.source_grid_.rows - 1));
  // Source corners A (u_i, v_j), C (u_i, v_j+1), D (u_i+1, v_j), F (u_i+1, v_j+1): AC and DF are
  // the cell's v-edges. A1, C1, D1, F1 are the corresponding target nodes.
  const glm::vec2 a = m.source_origin_ + glm::vec2(i, j) * m.source_cell_;
  const glm::vec2 f = a + m.source_cell_;
  const glm::vec2 a1 = m.target_origin_ + glm::vec2(i, j) * m.target_cell_;
  const glm::vec2 f1 = a1 + m.target_cell_;
  // O's arc-length ratios across the cell along u (BO/BE) and along v (AB/AC).
  float along_u = arc_ratio(a.x, f.x, o.x);
  float along_v = arc_ratio(a.y, f.y, o.y);
  const bool on_v_line = snap_to_border(along_u);  // O on the v-edge AC or DF (u = u_i or u_i+1)
  const bool on_u_line = snap_to_border(along_v);  // O on the u-edge AD or CF (v = v_j or v_j+1)

  MappedPoint result;
  glm::vec2 o1(0.0f);  // O1, in the target chart
  if (on_v_line && on_u_line) {
    // Mapping 1: the node in the same row and column.
    result.mapping_case = MappingCase::Node;
    o1 = a1 + glm::vec2(along_u, along_v) * m.target_cell_;
  } else if (on_v_line) {
    // Mapping 2 on a v-line: a/b from its lower node, kept as a1/b1 on the target's v-line.
    result.mapping_case = MappingCase::GridLine;
    o1 = {a1.x + along_u * m.target_cell_.x, at_arc_ratio(a1.y, f1.y, along_v)};
  } else if (on_u_line) {
    // Mapping 2 on a u-line: the same along u.
    result.mapping_case = MappingCase::GridLine;
    o1 = {at_arc_ratio(a1.x, f1.x, along_u), a1.y + along_v * m.target_cell_.y};
  } else {
    // Mapping 3. B on AC and E on DF share O's v, and both edges span [v_j, v_j+1], so
    // AB/AC = DE/DF; B1 on A1C1 and E1 on D1F1 keep those ratios.
    result.mapping_case = MappingCase::Cell;
    const float ab_over_ac = along_v;
    const float de_over_df = along_v;
    const glm::vec2 b1{a1.x, at_arc_ratio(a1.y, f1.y, ab_over_ac)};
    const glm::vec2 e1{f1.x, at_arc_ratio(a1.y, f1.y, de_over_df)};
    // v0, the mean v of B1 and E1; the u-direction curve v = v0 meets the target v-edges at B1'
    // and E1' (on this tensor-product grid B1 and E1 share v, so B1' = B1 and E1' = E1).
    const float v0 = 0.5f * (b1.y + e1.y);
    const glm::vec2 b1_prime{b1.x, v0};
    const glm::vec2 e1_prime{e1.x, v0};
    // O1 on B1'E1' with BO/BE = B1'O1/B1'E1'.
    const float bo_over_be = along_u;
    o1 = {at_arc_ratio(b1_prime.x, e1_prime.x, bo_over_be), v0};
  }
  const float height = m.height_scale_ * signed_height(m.source_, source_point);
  result.position = m.target_.point(o1) + height * m.target_.normal(o1);
  return result;
}

void map_points(const GridMapping& mapping, std::span<const glm::vec3> source_points,
                std::span<glm::vec3> target_points) {
  if (source_points.size() != target_points.size())
    throw InputError("map_points: " + std::to_string(source_points.size()) + " source points but " +
                     std::to_string(target_points.size()) + " target slots: expected the same count");
  for (std::size_t k = 0; k < source_points.size(); ++k) target_points[k] = map_point(mapping, source_points[k]);
}

std::string to_string(MappingCase mapping_case) {
  switch (mapping_case) {
    case MappingCase::Node: return "node";
    case MappingCase::GridLine: return "line";
    case MappingCase::Cell: break;
  }
  return "cell";
}

}  // namespace crowd::retarget
