// Target surfaces: the scaled source, or a plane or sphere patch (target_surface.h states the
// conventions). A patch is built in its frame for the driven chain, brought into the character's
// frame, mirrored for a mirror chain, and only then moved into the chain-root frame.
#include "retarget/method/target_surface.h"

#include <cmath>
#include <utility>

#include <glm/geometric.hpp>

#include "retarget/method/curve_mirror.h"
#include "retarget/scene/input_error.h"

namespace crowd::retarget {
namespace {

constexpr float kHalfPi = 1.57079632679f;
constexpr float kPi = 3.14159265359f;
// Directions closer to parallel than this (the sine of their angle) define no plane.
constexpr float kParallelSine = 1e-3f;

glm::vec3 unit(glm::vec3 v, const char* field) {
  const float length = glm::length(v);
  if (!(length > 0.0f) || !std::isfinite(length)) throw InputError(std::string("target: ") + field + ": expected a non-zero direction");
  return v / length;
}

// `v` made perpendicular to unit `n` and normalised; `field` names it when it is along n.
glm::vec3 perpendicular(glm::vec3 v, glm::vec3 n, const char* field) {
  const glm::vec3 part = v - n * glm::dot(n, v);
  if (!(glm::length(part) > kParallelSine * glm::length(v)))
    throw InputError(std::string("target: ") + field + ": expected a direction not along the patch's normal (or pole)");
  return glm::normalize(part);
}

// The character's frame from the world's: the inverse of character_to_world.
glm::vec3 world_point_to_character(const CharacterPlacement& c, glm::vec3 p) {
  const glm::vec3 d = p - c.position;
  const float cy = std::cos(c.yaw), sy = std::sin(c.yaw);
  return {cy * d.x - sy * d.z, d.y, sy * d.x + cy * d.z};
}

glm::vec3 world_direction_to_character(const CharacterPlacement& c, glm::vec3 d) {
  const float cy = std::cos(c.yaw), sy = std::sin(c.yaw);
  return {cy * d.x - sy * d.z, d.y, sy * d.x + cy * d.z};
}

struct Patch {
  MotionSurface surface;
  SourceGrid grid;
};

Patch plane_patch(const PlanePatch& plane, bool world, const TargetContext& context) {
  if (!(plane.size.x > 0.0f) || !(plane.size.y > 0.0f))
    throw InputError("target: size: expected a width and a height > 0 m");
  glm::vec3 center = plane.center, normal = unit(plane.normal, "normal"), up = plane.up;
  if (world) {
    center = world_point_to_character(context.character, center);
    normal = world_direction_to_character(context.character, normal);
    up = world_direction_to_character(context.character, up);
  }
  Patch patch;
  patch.surface.kind = SurfaceKind::Plane;
  patch.surface.origin = center;
  patch.surface.v_axis = perpendicular(up, normal, "up");
  patch.surface.u_axis = glm::cross(patch.surface.v_axis, normal);
  patch.grid.u0 = -0.5f * plane.size.x;
  patch.grid.u1 = 0.5f * plane.size.x;
  patch.grid.v0 = -0.5f * plane.size.y;
  patch.grid.v1 = 0.5f * plane.size.y;
  return patch;
}

Patch sphere_patch(const SpherePatch& sphere, bool world, const TargetContext& context) {
  const auto& lon = sphere.longitude;
  const auto& lat = sphere.latitude;
  if (!(lon.x < lon.y) || lon.x < -kPi || lon.y > kPi)
    throw InputError("target: longitude_deg: expected [from, to] with -180 <= from < to <= 180");
  if (!(lat.x < lat.y) || !(lat.x > -kHalfPi) || !(lat.y < kHalfPi))
    throw InputError("target: latitude_deg: expected [from, to] with -90 < from < to < 90 (the chart's poles have no "
                     "longitude)");
  glm::vec3 center = sphere.center, pole = unit(sphere.pole, "pole"), zero = sphere.zero;
  if (world) {
    center = world_point_to_character(context.character, center);
    pole = world_direction_to_character(context.character, pole);
    zero = world_direction_to_character(context.character, zero);
  }
  float radius = sphere.radius;
  if (sphere.about_chain_root) {
    center = context.chain_root;
    if (!(radius > 0.0f)) radius = sphere.radius_of_reach * context.max_reach;
  }
  if (!(radius > 0.0f) || !std::isfinite(radius)) throw InputError("target: radius: expected a radius > 0 m");
  Patch patch;
  patch.surface.kind = SurfaceKind::Sphere;
  patch.surface.center = center;
  patch.surface.radius = radius;
  patch.surface.v_axis = pole;
  const glm::vec3 w = perpendicular(zero, pole, "zero");
  patch.surface.u_axis = glm::cross(pole, w);
  patch.grid.u0 = radius * lon.x;
  patch.grid.u1 = radius * lon.y;
  patch.grid.v0 = radius * lat.x;
  patch.grid.v1 = radius * lat.y;
  return patch;
}

}  // namespace

SourceGrid source_grid_for(const TargetSpec& spec, const SourceGrid& stored) {
  SourceGrid grid = stored;
  if (spec.rows > 0) grid.rows = spec.rows;
  if (spec.columns > 0) grid.columns = spec.columns;
  validate_grid(grid, "target cells");
  return grid;
}

GridMapping make_target_mapping(const TargetSpec& spec, const TargetContext& context) {
  if (!context.curve) throw InputError("target: no curve to map");
  const VectorCurve& curve = *context.curve;
  const SourceGrid source_grid = source_grid_for(spec, curve.grid);
  if (spec.kind == TargetKind::Scaled) {
    const SurfaceGrid target = build_target_surface(curve.surface, source_grid, context.placement);
    return GridMapping(curve.surface, source_grid, target.surface, target.grid, context.placement.ratio);
  }
  const bool world = spec.frame == TargetFrame::World;
  Patch patch = spec.kind == TargetKind::Plane ? plane_patch(spec.plane, world, context)
                                               : sphere_patch(spec.sphere, world, context);
  patch.grid.rows = source_grid.rows;
  patch.grid.columns = source_grid.columns;
  // A chain-root sphere is centred on the drive's own root already; anything else was given for
  // the driven chain and is reflected onto the mirror chain's side.
  const bool own_root = spec.kind == TargetKind::Sphere && spec.sphere.about_chain_root;
  if (context.mirrored) {
    const glm::vec3 center = patch.surface.center;
    patch.surface = mirror_surface(patch.surface);
    if (own_root) patch.surface.center = center;
    patch.grid = mirror_grid(patch.grid);
  }
  patch.surface.origin -= context.chain_root;
  patch.surface.center -= context.chain_root;
  // A point off the source surface keeps its height, scaled like the patch's cells are.
  const glm::vec2 source_cell = cell_size(source_grid), target_cell = cell_size(patch.grid);
  const float height_scale = std::sqrt(target_cell.x * target_cell.y / (source_cell.x * source_cell.y));
  return GridMapping(curve.surface, source_grid, patch.surface, patch.grid, height_scale);
}

std::string to_string(TargetKind kind) {
  switch (kind) {
    case TargetKind::Scaled: return "scaled";
    case TargetKind::Plane: return "plane";
    case TargetKind::Sphere: return "sphere";
  }
  return "scaled";
}

std::string to_string(ReachMode mode) {
  switch (mode) {
    case ReachMode::Clamp: return "clamp";
    case ReachMode::Drop: return "drop";
    case ReachMode::Fit: return "fit";
  }
  return "clamp";
}

std::string to_string(StartPlacement place) {
  return place == StartPlacement::CurveStart ? "curve-start" : "rest-effector";
}

ReachMode parse_reach_mode(std::string_view name, const std::string& where) {
  for (const ReachMode mode : {ReachMode::Clamp, ReachMode::Drop, ReachMode::Fit})
    if (name == to_string(mode)) return mode;
  throw InputError(where + ": expected \"clamp\", \"drop\" or \"fit\", got \"" + std::string(name) + "\"");
}

StartPlacement parse_start_placement(std::string_view name, const std::string& where) {
  for (const StartPlacement place : {StartPlacement::CurveStart, StartPlacement::RestEffector})
    if (name == to_string(place)) return place;
  throw InputError(where + ": expected \"curve-start\" or \"rest-effector\", got \"" + std::string(name) + "\"");
}

}  // namespace crowd::retarget
