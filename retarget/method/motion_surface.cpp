// Motion surface (paper II.B step 6): charts and the fit. The paper only says "determine the
// movement surface in line with the movement characteristics"; the plane-or-sphere choice by
// residual and every constant below are ours (motion_surface.h states the contract).
//
// Everything is computed in double and rounded once at the end: fits sum thousands of squared
// float coordinates, and the sphere chart's trigonometry must round-trip to ~1e-7 of the radius.
#include "retarget/method/motion_surface.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <string>
#include <utility>

#include <glm/geometric.hpp>

#include "retarget/method/finite.h"
#include "retarget/scene/input_error.h"
#include "retarget/method/symmetric_eigen.h"

namespace crowd::retarget {
namespace {

using DVec3 = glm::dvec3;

// Below this the fallbacks take over: a projection of the reference axis shorter than this is
// too close to parallel to define a direction, and so is a mean of unit directions.
constexpr double kParallelLimit = 1e-3;
// A normal component at most this large counts as zero when choosing the normal's sign.
constexpr double kSignEpsilon = 1e-6;
// Points spread across a line by at most this fraction (in variance) of their spread along it
// are collinear: float input rounds exact collinear points to ~1e-14 of it.
constexpr double kCollinearVarianceRatio = 1e-10;
// A sphere about the chain root needs the points at least this far from it (m).
constexpr double kMinSphereRadius = 1e-6;

DVec3 w_of(const MotionSurface& surface) {
  return glm::cross(DVec3(surface.u_axis), DVec3(surface.v_axis));
}

// The unit projection of `reference` perpendicular to unit `n`, or nothing when they are
// (nearly) parallel.
bool perpendicular_part(DVec3 reference, DVec3 n, DVec3& out) {
  const DVec3 projected = reference - glm::dot(reference, n) * n;
  const double length = glm::length(projected);
  if (length < kParallelLimit) return false;
  out = projected / length;
  return true;
}

// Chart axes around the unit surface direction `n` (plane normal or sphere chart centre): v_axis
// as close to +Y (up) as possible, −Z (away from where characters face) when n is vertical, so a
// horizontal plane gets u_axis = +X like the 2D chart.
void set_axes(MotionSurface& surface, DVec3 n) {
  DVec3 v(0.0);
  if (!perpendicular_part(DVec3(0.0, 1.0, 0.0), n, v)) perpendicular_part(DVec3(0.0, 0.0, -1.0), n, v);
  surface.v_axis = glm::vec3(v);
  surface.u_axis = glm::vec3(glm::normalize(glm::cross(v, n)));
}

// The sign convention of a plane's normal: positive z, else positive x, else positive y.
DVec3 oriented(DVec3 n) {
  const double key = std::abs(n.z) > kSignEpsilon ? n.z : std::abs(n.x) > kSignEpsilon ? n.x : n.y;
  return key < 0.0 ? -n : n;
}

struct Fit {
  MotionSurface surface;
  double residual = 0.0;
};

Fit fit_plane(std::span<const glm::vec3> points) {
  const double count = static_cast<double>(points.size());
  DVec3 centroid(0.0);
  for (const glm::vec3& p : points) centroid += DVec3(p);
  centroid /= count;
  Matrix3d covariance{};
  for (const glm::vec3& p : points) {
    const DVec3 d = DVec3(p) - centroid;
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 3; ++c) covariance[r][c] += d[r] * d[c] / count;
  }
  const SymmetricEigen3 eigen = symmetric_eigen(covariance);
  DVec3 normal(0.0, 0.0, 1.0);  // all points coincide: every plane through them fits
  if (eigen.values[1] > kCollinearVarianceRatio * eigen.values[2]) {
    normal = eigen.vectors[0];
  } else if (eigen.values[2] > 0.0) {
    // A line: every plane through it fits exactly; take the one facing +Z (+X if the line is
    // along Z), so a straight stroke drawn in front of the character gets its frontal plane.
    const DVec3 direction = eigen.vectors[2];
    if (!perpendicular_part(DVec3(0.0, 0.0, 1.0), direction, normal))
      perpendicular_part(DVec3(1.0, 0.0, 0.0), direction, normal);
  }
  normal = oriented(normal);

  Fit fit;
  fit.surface.kind = SurfaceKind::Plane;
  fit.surface.origin = glm::vec3(centroid);
  set_axes(fit.surface, normal);
  double sum = 0.0;
  for (const glm::vec3& p : points) {
    const double h = glm::dot(DVec3(p) - centroid, normal);
    sum += h * h;
  }
  fit.residual = std::sqrt(sum / count);
  return fit;
}

Fit fit_sphere(std::span<const glm::vec3> points, glm::vec3 chain_root) {
  const DVec3 centre(chain_root);
  const double count = static_cast<double>(points.size());
  double radius = 0.0;
  DVec3 direction_sum(0.0);
  DVec3 first_direction(0.0, 0.0, 1.0);
  bool have_first = false;
  for (const glm::vec3& p : points) {
    const DVec3 d = DVec3(p) - centre;
    const double length = glm::length(d);
    radius += length / count;
    if (length > 0.0) {
      direction_sum += d / length;
      if (!have_first) first_direction = d / length;
      have_first = true;
    }
  }
  double sum = 0.0;
  for (const glm::vec3& p : points) {
    const double e = glm::length(DVec3(p) - centre) - radius;
    sum += e * e;
  }
  const DVec3 mean_direction = direction_sum / count;
  const double mean_length = glm::length(mean_direction);
  const DVec3 w = mean_length >= kParallelLimit ? mean_direction / mean_length : first_direction;

  Fit fit;
  fit.surface.kind = SurfaceKind::Sphere;
  fit.surface.center = chain_root;
  fit.surface.radius = static_cast<float>(radius);
  set_axes(fit.surface, w);
  fit.residual = std::sqrt(sum / count);
  return fit;
}

std::string describe(glm::vec3 p) {
  return "(" + std::to_string(p.x) + ", " + std::to_string(p.y) + ", " + std::to_string(p.z) + ")";
}

}  // namespace

glm::vec3 MotionSurface::point(glm::vec2 uv) const {
  if (kind == SurfaceKind::Plane) return origin + uv.x * u_axis + uv.y * v_axis;
  if (!(radius > 0.0f)) return center;
  const double r = radius;
  const double lambda = uv.x / r;
  const double phi = uv.y / r;
  const DVec3 direction = std::cos(phi) * std::cos(lambda) * w_of(*this) +
                          std::cos(phi) * std::sin(lambda) * DVec3(u_axis) + std::sin(phi) * DVec3(v_axis);
  return glm::vec3(DVec3(center) + r * direction);
}

glm::vec2 MotionSurface::chart(glm::vec3 p) const {
  if (kind == SurfaceKind::Plane) {
    const glm::vec3 d = p - origin;
    return {glm::dot(d, u_axis), glm::dot(d, v_axis)};
  }
  if (!(radius > 0.0f)) return {0.0f, 0.0f};
  // Central projection onto the sphere, then longitude λ from w towards u_axis and latitude φ
  // towards v_axis; atan2 keeps both finite at the centre and at the chart's poles (λ = 0 there).
  const DVec3 d = DVec3(p) - DVec3(center);
  const double x = glm::dot(d, w_of(*this));
  const double y = glm::dot(d, DVec3(u_axis));
  const double z = glm::dot(d, DVec3(v_axis));
  const double r = radius;
  return {static_cast<float>(r * std::atan2(y, x)), static_cast<float>(r * std::atan2(z, std::hypot(x, y)))};
}

glm::vec3 MotionSurface::normal(glm::vec2 uv) const {
  if (kind == SurfaceKind::Plane || !(radius > 0.0f)) return glm::vec3(w_of(*this));
  const double lambda = uv.x / static_cast<double>(radius);
  const double phi = uv.y / static_cast<double>(radius);
  return glm::vec3(std::cos(phi) * std::cos(lambda) * w_of(*this) + std::cos(phi) * std::sin(lambda) * DVec3(u_axis) +
                   std::sin(phi) * DVec3(v_axis));
}

MotionSurface fit_motion_surface(std::span<const glm::vec3> points, int dimension, glm::vec3 chain_root,
                                 const SurfaceFitOptions& options) {
  if (dimension != 2 && dimension != 3)
    throw InputError("motion surface: dimension: expected 2 or 3, got " + std::to_string(dimension));
  if (points.size() < 3)
    throw InputError("motion surface: expected at least 3 points, got " + std::to_string(points.size()));
  for (std::size_t i = 0; i < points.size(); ++i)
    if (!finite(points[i]))
      throw InputError("motion surface: points[" + std::to_string(i) + "]: expected finite coordinates, got " +
                       describe(points[i]));
  if (!finite(chain_root))
    throw InputError("motion surface: chain_root: expected finite coordinates, got " + describe(chain_root));
  if (!std::isfinite(options.planar_tolerance) || options.planar_tolerance < 0.0f)
    throw InputError("motion surface: planar_tolerance: expected a finite number >= 0, got " +
                     std::to_string(options.planar_tolerance));

  if (dimension == 2) {
    if (options.force == SurfaceKind::Sphere)
      throw InputError("motion surface: a 2D curve moves in its plane; a sphere cannot be forced");
    glm::dvec2 centroid(0.0);
    double sum = 0.0;
    for (const glm::vec3& p : points) {
      centroid += glm::dvec2(p.x, p.y);
      sum += static_cast<double>(p.z) * p.z;
    }
    const double count = static_cast<double>(points.size());
    MotionSurface plane;
    plane.origin = glm::vec3(glm::vec2(centroid / count), 0.0f);
    plane.fit_residual = static_cast<float>(std::sqrt(sum / count));
    return plane;
  }

  Fit plane = fit_plane(points);
  Fit sphere = fit_sphere(points, chain_root);
  plane.surface.fit_residual = static_cast<float>(plane.residual);
  sphere.surface.fit_residual = static_cast<float>(sphere.residual);
  if (options.force == SurfaceKind::Plane) return plane.surface;
  if (options.force == SurfaceKind::Sphere) {
    if (!(sphere.surface.radius >= kMinSphereRadius))
      throw InputError("motion surface: a sphere about the chain root " + describe(chain_root) +
                       " was forced, but the points lie at the root (mean distance " +
                       std::to_string(sphere.surface.radius) + " m)");
    return sphere.surface;
  }
  double extent = 0.0;
  for (const glm::vec3& p : points)
    extent = std::max(extent, 2.0 * glm::length(DVec3(p) - DVec3(plane.surface.origin)));
  const bool planar = plane.residual <= options.planar_tolerance * extent && plane.residual <= sphere.residual;
  return planar || !(sphere.surface.radius >= kMinSphereRadius) ? plane.surface : sphere.surface;
}

std::string to_string(SurfaceKind kind) { return kind == SurfaceKind::Plane ? "plane" : "sphere"; }

}  // namespace crowd::retarget
