// The motion surface (paper II.B step 6, III.C): the surface an end effector moves on, with a
// (u, v) parameterisation that the grid mapping meshes. In 2D it is the plane of the curve; in 3D
// it is the curve's best-fit plane when the curve is close to planar, or a sphere about the
// chain root when the curve lies on a reach shell.
//
// Parameterisation: both kinds map (u, v) to a point and back, in metres of arc length at the
// chart's centre, so grids on two surfaces of different size compare:
//   plane:  p(u, v) = origin + u · u_axis + v · v_axis          (u_axis ⟂ v_axis, both unit)
//   sphere: p(u, v) = center + radius · (cos φ cos λ · w + cos φ sin λ · u_axis + sin φ · v_axis)
//           with λ = u / radius, φ = v / radius, w = cross(u_axis, v_axis): (0, 0) is
//           center + radius · w, u runs along the chart's equator and v along its meridian.
#pragma once
#include <optional>
#include <span>
#include <string>

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

namespace crowd::retarget {

enum class SurfaceKind { Plane, Sphere };

struct MotionSurface {
  SurfaceKind kind = SurfaceKind::Plane;
  glm::vec3 origin{0.0f};           // plane: p(0,0); sphere: unused (center + radius · w is p(0,0))
  glm::vec3 center{0.0f};           // sphere only
  float radius = 0.0f;              // sphere only (m)
  glm::vec3 u_axis{1.0f, 0.0f, 0.0f};
  glm::vec3 v_axis{0.0f, 1.0f, 0.0f};
  float fit_residual = 0.0f;        // RMS distance of the fitted points to the surface (m)

  glm::vec3 point(glm::vec2 uv) const;     // (u, v) -> point on the surface
  glm::vec2 chart(glm::vec3 point) const;  // point (projected onto the surface) -> (u, v)
  glm::vec3 project(glm::vec3 point) const { return this->point(chart(point)); }
  glm::vec3 normal(glm::vec2 uv) const;    // unit normal at (u, v)
};

struct SurfaceFitOptions {
  std::optional<SurfaceKind> force;  // none: choose by residual
  // 3D only: the plane is chosen when its RMS residual is at most this fraction of the curve's
  // extent and not worse than the sphere's; else the sphere about `chain_root`.
  float planar_tolerance = 0.02f;
};

// Fits the motion surface of `points` (a 2D curve always gives the XY plane through its points).
// `chain_root` is the sphere's centre candidate (the standard model's chain root, usually the
// origin of the chain-root frame).
//   2D: the XY plane, origin at the centroid with z = 0, u_axis = +X, v_axis = +Y.
//   3D plane: total least squares (normal = the covariance's smallest eigenvector), origin at the
//     centroid. Collinear or coincident points are not an error: their plane is the one through
//     the line whose normal is closest to +Z (+X for a line along Z; +Z when all coincide).
//   3D sphere: centre chain_root, radius the mean distance to it; w = cross(u_axis, v_axis) is
//     the normalised mean of the unit directions from the centre to the points (the first point
//     off the centre when that mean is shorter than 1e-3: a curve all around the root).
//   Axis signs: a plane's normal has z > 0 (|z| <= 1e-6: x > 0, then y > 0). v_axis is the unit
//   projection of +Y perpendicular to the normal (plane) or to w (sphere), or of -Z when that
//   projection is shorter than 1e-3; u_axis = cross(v_axis, normal or w).
//   Choice: the plane when its RMS residual <= planar_tolerance × extent (twice the largest
//   distance of a point from the centroid) and <= the sphere's; `force` overrides.
// Throws InputError if fewer than 3 points, a point, chain_root or option is not finite, the
// dimension is not 2 or 3, a sphere is forced on a 2D curve, or a sphere is forced while the
// points' mean distance to chain_root is under 1e-6 m.
MotionSurface fit_motion_surface(std::span<const glm::vec3> points, int dimension, glm::vec3 chain_root,
                                 const SurfaceFitOptions& options = {});

std::string to_string(SurfaceKind kind);  // "plane", "sphere"

}  // namespace crowd::retarget
