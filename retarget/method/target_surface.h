// The target motion surface of a character's driven chain (paper II.B step 6: "determine the
// surface of movement of direct target object"; III.C: the target plane of motion meshed like
// the source), and its grid. The paper scales the source surface by the bone-length ratio; a
// target can also be a surface of its own, so that the grid mapping (retarget/method/grid_mapping.h)
// carries the curve onto a patch that is not a scaled copy of the source: the curve traced on a
// wall in front of the character, wiped on a table, drawn on a globe, or a 2D stroke developed
// onto a sphere (the shoe-last development of the paper's reference [12]).
//
// Kinds:
//   - Scaled (default): the source surface scaled by the ratio about the chain root and placed
//     on the effector (build_target_surface in retarget/method/grid_mapping.h); the grid is the source
//     grid scaled alike, so the mapping works out to the placement.
//   - Plane: a rectangle of a plane, `size` (width along u, height along v, m) about `center`;
//     the plane's normal is `normal`, its v axis `up` made perpendicular to the normal, and its
//     u axis up × normal (for a wall in front of a character facing +Z: normal +Z, up +Y, so u is
//     +X, the character's left, as on a 2D curve's XY plane). The grid is the rectangle.
//   - Sphere: a latitude/longitude patch of a sphere: `center` (or the chain root) and
//     `radius`; latitude from the equator toward `pole`, longitude about the pole from the
//     meridian through `zero` (made perpendicular to the pole), growing toward pole × zero (for
//     pole +Y and zero +Z, toward +X). This is the chart of retarget/method/motion_surface.h with
//     v_axis = pole, w = zero and u_axis = pole × zero; the grid spans the patch in arc length on
//     the chart's equator and meridians (u = r λ, v = r φ).
//   Plane and sphere patches are given in the character's frame (its root on the ground and its
//   heading, in metres, not scaled with the character: a child and a giant reach a wall at the
//   same place differently) or in the world (one patch that every character maps onto).
//
// The grid's cells: a target's rows × columns (the stored curve's by default). The paper meshes
// both sides alike ("all of them have the same quantity of grids"), so the stored curve's source
// region is meshed again with the target's cells; each side keeps its own extent and aspect, so
// the grids are not similar in general and the mapping's three cases (a node to its node, a/b
// kept on a grid line, the B, E, B1, E1 and v0 construction inside a cell) do real work.
//
// A mirror chain (scenes: kinds[].mirror_chain) follows the mirrored curve onto the mirrored
// patch: reflected across the character's YZ plane like the curve (retarget/method/curve_mirror.h).
#pragma once
#include <string>
#include <string_view>

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include "retarget/method/curve_scaling.h"
#include "retarget/method/grid_mapping.h"
#include "retarget/method/reach.h"
#include "retarget/method/vector_curve.h"

namespace crowd::retarget {

enum class TargetKind { Scaled, Plane, Sphere };
enum class TargetFrame { Character, World };

// What the reach does with the mapped curve (paper IV.B: "we must limit the area of mapping
// motion curve, and only in the area within the scope the point can be effective"):
//   Clamp: a target outside the reachable area is moved onto its nearest point (retarget/method/reach.h);
//   Drop: a target outside it is not effective: the effector holds the last reachable target
//         before it on the curve (retarget/method/reach_drop.h);
//   Fit:  the target surface is resized and moved on itself once, so that the whole mapped curve
//         lies inside the reachable area with a margin (retarget/method/reach_fit.h); the clamp stays as
//         a safety net and should never fire.
enum class ReachMode { Clamp, Drop, Fit };

// Step 5, where a scaled curve's start goes: where a scaled copy of the standard model holds its
// effector when the curve starts (ratio × start in the chain-root frame, so the scaled curve is
// used as it is), or onto the character's effector at rest (the paper read literally).
enum class StartPlacement { CurveStart, RestEffector };

struct PlanePatch {
  glm::vec3 center{0.0f, 1.3f, 0.45f};  // m, in the target's frame
  glm::vec3 normal{0.0f, 0.0f, 1.0f};   // unit
  glm::vec3 up{0.0f, 1.0f, 0.0f};       // not along the normal
  glm::vec2 size{0.5f, 0.35f};          // m: width (u), height (v), each > 0
};

struct SpherePatch {
  bool about_chain_root = false;       // centre on the chain's root (ignores `center`)
  glm::vec3 center{0.0f, 1.3f, 0.6f};  // m, in the target's frame
  float radius = 0.0f;                 // m, > 0; 0 with about_chain_root: radius_of_reach
  float radius_of_reach = 0.8f;        // fraction of the chain's largest reach, (0, 1]
  glm::vec3 pole{0.0f, 1.0f, 0.0f};    // unit
  glm::vec3 zero{0.0f, 0.0f, 1.0f};    // longitude 0; not along the pole
  glm::vec2 longitude{-0.6981317f, 0.6981317f};  // rad (±40°), λ0 < λ1, within [−π, π]
  glm::vec2 latitude{-0.5235988f, 0.5235988f};   // rad (±30°), φ0 < φ1, within (−π/2, π/2)
};

struct TargetSpec {
  TargetKind kind = TargetKind::Scaled;
  TargetFrame frame = TargetFrame::Character;
  PlanePatch plane;
  SpherePatch sphere;
  int rows = 0;     // cells along v; 0: the stored grid's
  int columns = 0;  // cells along u; 0: the stored grid's
  ReachMode reach = ReachMode::Clamp;
  float fit_margin = 0.05f;  // Fit: fraction of the reachable area's thickness (and angular
                             // width) kept free on each side, [0, 0.45]
  StartPlacement placement = StartPlacement::CurveStart;
};

// Where a character stands, for patches given in the world: its root on the ground and heading.
struct CharacterPlacement {
  glm::vec3 position{0.0f};
  float yaw = 0.0f;
};

// Everything one drive's target needs besides the spec, in the character's chain-root frame.
struct TargetContext {
  const VectorCurve* curve = nullptr;  // the curve the drive follows (mirrored for a mirror chain)
  Placement placement;                 // steps 4 and 5 (Scaled targets)
  glm::vec3 chain_root{0.0f};          // character frame (m)
  float max_reach = 0.0f;              // the chain's largest reach (m), for radius_of_reach
  CharacterPlacement character;        // for World patches
  bool mirrored = false;               // the drive is a mirror chain's
};

// The stored curve's source grid meshed with the spec's cells (its own when they are 0).
SourceGrid source_grid_for(const TargetSpec& spec, const SourceGrid& stored);

// The mapping of one drive: the curve's surface and source grid (source_grid_for) onto the
// spec's target surface and grid, in the chain-root frame. Throws InputError naming the field
// for a patch that cannot be built (a zero size, an up along the normal, a radius of 0, a
// latitude at a pole).
GridMapping make_target_mapping(const TargetSpec& spec, const TargetContext& context);

std::string to_string(TargetKind kind);       // "scaled", "plane", "sphere"
std::string to_string(ReachMode mode);        // "clamp", "drop", "fit"
std::string to_string(StartPlacement place);  // "curve-start", "rest-effector"
// The inverses; anything else is an InputError naming `where` and the accepted names.
ReachMode parse_reach_mode(std::string_view name, const std::string& where);
StartPlacement parse_start_placement(std::string_view name, const std::string& where);

}  // namespace crowd::retarget
