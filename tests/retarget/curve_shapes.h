// Test curves with known geometry for the curve, cusp, metric and vectorization tests: circles,
// polygons sampled along their sides, the Teh–Chin chromosome benchmark, and the rigid and
// similarity transforms the invariance tests apply to them.
#pragma once
#include <cmath>
#include <filesystem>
#include <numbers>
#include <optional>
#include <vector>

#include <glm/geometric.hpp>
#include <glm/mat3x3.hpp>
#include <glm/vec3.hpp>

#include "retarget/method/curve.h"
#include "retarget/scene/curve_csv.h"

namespace crowd::retarget::test {

inline constexpr double kPi = std::numbers::pi;

// n samples on a circle of `radius` about `center` in the XY plane, counter-clockwise from angle 0.
inline std::vector<glm::vec3> circle(int n, float radius, glm::vec3 center = glm::vec3(0.0f)) {
  std::vector<glm::vec3> points;
  for (int i = 0; i < n; ++i) {
    const double angle = 2.0 * kPi * i / n;
    points.push_back(center + radius * glm::vec3(static_cast<float>(std::cos(angle)), static_cast<float>(std::sin(angle)), 0.0f));
  }
  return points;
}

// The corners of a regular polygon (first corner at angle `phase`), each side sampled with
// `per_side` steps: corner c is sample c * per_side. Closed (the first corner is not repeated).
inline std::vector<glm::vec3> polygon(int corners, int per_side, float radius, double phase = 0.0) {
  std::vector<glm::vec3> points;
  for (int c = 0; c < corners; ++c) {
    const double a0 = phase + 2.0 * kPi * c / corners, a1 = phase + 2.0 * kPi * (c + 1) / corners;
    const glm::dvec3 p0(std::cos(a0), std::sin(a0), 0.0), p1(std::cos(a1), std::sin(a1), 0.0);
    for (int s = 0; s < per_side; ++s) points.emplace_back(double(radius) * (p0 + (p1 - p0) * (double(s) / per_side)));
  }
  return points;
}

// The axis-aligned square [0, side]², counter-clockwise from (0, 0), `per_side` steps a side;
// integer coordinates when side / per_side is an integer. Corners at samples 0, per_side, ...
inline std::vector<glm::vec3> square(int per_side, float side) {
  const glm::vec3 corners[4] = {{0, 0, 0}, {side, 0, 0}, {side, side, 0}, {0, side, 0}};
  std::vector<glm::vec3> points;
  for (int c = 0; c < 4; ++c)
    for (int s = 0; s < per_side; ++s)
      points.push_back(corners[c] + (corners[(c + 1) % 4] - corners[c]) * (float(s) / float(per_side)));
  return points;
}

inline RawCurve curve_of(std::vector<glm::vec3> points, bool closed, int dimension = 2, float rate = 30.0f) {
  RawCurve curve;
  curve.dimension = dimension;
  curve.closed = closed;
  curve.points = std::move(points);
  for (std::size_t i = 0; i < curve.points.size(); ++i) curve.times.push_back(static_cast<float>(static_cast<double>(i) / rate));
  return curve;
}

// Rotation by `angle` (radians) about the unit `axis`.
inline glm::mat3 rotation(double angle, glm::dvec3 axis) {
  axis = glm::normalize(axis);
  const double c = std::cos(angle), s = std::sin(angle), t = 1.0 - c;
  const glm::dmat3 r(t * axis.x * axis.x + c, t * axis.x * axis.y + s * axis.z, t * axis.x * axis.z - s * axis.y,
                     t * axis.x * axis.y - s * axis.z, t * axis.y * axis.y + c, t * axis.y * axis.z + s * axis.x,
                     t * axis.x * axis.z + s * axis.y, t * axis.y * axis.z - s * axis.x, t * axis.z * axis.z + c);
  return glm::mat3(r);
}

// p -> scale · R · p + offset, computed in double and rounded once.
inline std::vector<glm::vec3> transformed(const std::vector<glm::vec3>& points, const glm::mat3& r, double scale,
                                          glm::dvec3 offset) {
  std::vector<glm::vec3> out;
  for (const glm::vec3& p : points) out.emplace_back(scale * (glm::dmat3(r) * glm::dvec3(p)) + offset);
  return out;
}

// The first `shift` samples moved to the end: sample i of the result is sample (i + shift) % n.
inline std::vector<glm::vec3> rotated_start(const std::vector<glm::vec3>& points, int shift) {
  std::vector<glm::vec3> out(points.begin() + shift, points.end());
  out.insert(out.end(), points.begin(), points.begin() + shift);
  return out;
}

inline std::filesystem::path chromosome_path() {
  return std::filesystem::path(CROWD_SHARED_DATA_DIR) / "curves" / "tehchin_chromosome_60.csv";
}

// The 60-point chromosome curve (closed), or nullopt when the shared data is absent.
inline std::optional<RawCurve> chromosome() {
  if (!std::filesystem::exists(chromosome_path())) return std::nullopt;
  return load_curve_csv(chromosome_path(), {.closed = true});
}

}  // namespace crowd::retarget::test
