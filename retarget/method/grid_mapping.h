// Grid mapping (paper III.C, "mapping algorithm based on scaling transformation"; II.B step 7):
// the source region of the motion surface and the target's motion surface are meshed with the
// same M × N grid, and a curve point is carried from its source cell to the corresponding target
// cell by the paper's three cases:
//   (a) on a grid node: the corresponding target node;
//   (b) on a grid line: a/b = a1/b1, arc lengths from the line's lower node to the point and to
//       the next node, along the corresponding target grid line;
//   (c) inside a cell (Mapping 3): B and E are where the u-direction curve through O crosses the
//       cell's v-edges AC and DF; B1, E1 lie on A1C1, D1F1 with AB/AC = A1B1/A1C1 and
//       DE/DF = D1E1/D1F1; v0 is the mean of their v; the u-direction curve at v0 meets the
//       target v-edges at B1', E1'; O1 lies on it with BO/BE = B1'O1/B1'E1' in arc length.
//
// Grids are chart rectangles (SourceGrid, retarget/method/vector_curve.h, serves both sides): node
// (i, j) is the chart point (u0 + i·Δu, v0 + j·Δv), grid lines are chart iso-lines (a plane's
// straight segments; on a sphere, meridian arcs along v and circle-of-latitude arcs along u).
// Arc length along an iso-line is |Δ| times a factor constant on that line (plane: 1; sphere:
// 1 along v, |cos(v / r)| along u; iso_arc_length), so every ratio of arc lengths the paper
// takes on one line is exactly the ratio of chart parameters, and that is how it is computed.
// On such tensor-product grids B1 and E1 share their v, so v0 is exact and B1' = B1, E1' = E1.
//
// Decisions where the paper is vague:
// - "On a node / on a line" means within kOnGridLineTolerance of a cell's size, measured in the
//   chart: a ten-thousandth of a cell, well above what float rounding of a point and its chart
//   leaves (a node written as a point comes back a few millionths of a cell off), well below
//   anything visible; such a point is snapped onto the node or line. The three cases agree on cell borders,
//   so the mapping is continuous everywhere and snapping moves a result by at most the tolerance
//   times the target cell's size.
// - Points outside the source grid are extrapolated from the border cell (the nearest cell's
//   construction with ratios outside [0, 1]), which continues the mapping without a kink;
//   clamping would flatten the curve against the grid border.
// - A point off the source surface keeps its signed height above it (plane: along the normal;
//   sphere: radially), times height_scale, above its image: the paper maps points that lie on
//   the surface, and this keeps a 3D curve's residual detail instead of flattening it.
// - The target surface for a character (build_target_surface) is the source surface scaled by
//   the bone-length ratio about the chain root and placed on the target's effector (step 5):
//   plane: the placed source plane, with the source's axes, through the placed start when the
//   start lies on the source plane (the mapping of a point then equals Placement::apply, for
//   points off the plane too); sphere: the scaled source sphere (centre the target chain root
//   when the source sphere is about the standard chain root, radius ratio · r), its
//   chart rotated about the centre by the smallest rotation that turns the scaled start's
//   direction onto the effector's. Both grids have the same cells, scaled by the ratio.
#pragma once
#include <span>
#include <string>

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include "retarget/method/curve_scaling.h"
#include "retarget/method/motion_surface.h"
#include "retarget/method/vector_curve.h"

namespace crowd::retarget {

inline constexpr int kMaxGridCells = 1024;            // per side
inline constexpr float kOnGridLineTolerance = 1e-4f;  // fraction of a cell's size
inline constexpr float kMinGridSide = 1e-3f;          // m: fit_source_grid widens shorter sides

// Throws InputError naming `where` unless rows and columns are in [1, kMaxGridCells] and u0 < u1,
// v0 < v1 are finite.
void validate_grid(const SourceGrid& grid, const std::string& where);

// One cell's size in chart coordinates: ((u1 − u0) / columns, (v1 − v0) / rows).
glm::vec2 cell_size(const SourceGrid& grid);

// Chart coordinates of node (column, row): u0 + column · (u1 − u0) / columns, likewise v.
glm::vec2 grid_node(const SourceGrid& grid, int column, int row);

// The source grid of a curve: the bounding rectangle of the points' chart coordinates, grown on
// every side by margin × its longer side, then any side shorter than kMinGridSide widened about
// its middle to that. Throws InputError for no points, a non-finite point, rows or columns
// outside [1, kMaxGridCells], or a margin that is not finite and >= 0.
SourceGrid fit_source_grid(const MotionSurface& surface, std::span<const glm::vec3> points, int rows, int columns,
                           float margin = 0.1f);

// Arc length (m) on `surface` of the chart path from `from` along its u-line to (to.u, from.v),
// then along the v-line to `to`; for two points on one iso-line, the arc between them. Closed
// form: plane |Δu| + |Δv|; sphere |cos(from.v / r)| · |Δu| + |Δv| (a circle-of-latitude arc,
// a great-circle arc on the chart's equator, then a meridian arc).
float iso_arc_length(const MotionSurface& surface, glm::vec2 from, glm::vec2 to);

struct SurfaceGrid {
  MotionSurface surface;
  SourceGrid grid;
};

// The target's motion surface and grid for one character (see the decisions above), in the
// target's chain-root frame. Throws InputError for an invalid grid, surface or placement.
SurfaceGrid build_target_surface(const MotionSurface& source, const SourceGrid& source_grid,
                                 const Placement& placement);

enum class MappingCase { Node, GridLine, Cell };  // the paper's cases (a), (b), (c)

std::string to_string(MappingCase mapping_case);  // "node", "line", "cell"

struct MappedPoint {
  glm::vec3 position{0.0f};
  MappingCase mapping_case = MappingCase::Cell;
};

// Built once per character; map_point then allocates nothing.
class GridMapping {
 public:
  // Both surfaces with orthonormal axes (within 1e-3), spheres with radius > 0, both grids valid
  // with the same rows and columns, height_scale finite and >= 0; else InputError.
  GridMapping(const MotionSurface& source, const SourceGrid& source_grid, const MotionSurface& target,
              const SourceGrid& target_grid, float height_scale = 1.0f);

  const MotionSurface& source() const { return source_; }
  const SourceGrid& source_grid() const { return source_grid_; }
  const MotionSurface& target() const { return target_; }
  const SourceGrid& target_grid() const { return target_grid_; }
  float height_scale() const { return height_scale_; }

 private:
  friend MappedPoint map_point_traced(const GridMapping& mapping, glm::vec3 source_point);

  MotionSurface source_;
  SourceGrid source_grid_;
  MotionSurface target_;
  SourceGrid target_grid_;
  float height_scale_ = 1.0f;
  glm::vec2 source_origin_{0.0f};  // (u0, v0)
  glm::vec2 source_cell_{1.0f};    // (Δu, Δv)
  glm::vec2 target_origin_{0.0f};
  glm::vec2 target_cell_{1.0f};
};

// The per-character mapping: build_target_surface, with the placement's ratio as height scale.
GridMapping make_character_mapping(const MotionSurface& source, const SourceGrid& source_grid,
                                   const Placement& placement);

// Maps one point of the stored curve (source frame) to the target frame, saying which case
// applied. Allocates nothing; finite for every finite input.
MappedPoint map_point_traced(const GridMapping& mapping, glm::vec3 source_point);

inline glm::vec3 map_point(const GridMapping& mapping, glm::vec3 source_point) {
  return map_point_traced(mapping, source_point).position;
}

// Maps every point; the spans must have the same size (a mismatch is an InputError). Otherwise
// allocates nothing.
void map_points(const GridMapping& mapping, std::span<const glm::vec3> source_points,
                std::span<glm::vec3> target_points);

}  // namespace crowd::retarget
