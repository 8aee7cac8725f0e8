#include "retarget/method/dominant_point_metrics.h"

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include <glm/geometric.hpp>
#include <glm/vec3.hpp>

#include "retarget/method/curve.h"
#include "retarget/scene/input_error.h"
#include "retarget/method/segment_distance.h"

namespace crowd::retarget {
namespace {

using DVec3 = glm::dvec3;

// Distance from p to the line through a and b (to a itself when a == b).
double distance_to_line(DVec3 p, DVec3 a, DVec3 b) {
  const DVec3 chord = b - a;
  const double length2 = glm::dot(chord, chord);
  if (length2 == 0.0) return glm::length(p - a);
  return glm::length(glm::cross(p - a, chord)) / std::sqrt(length2);
}

std::vector<int> validated(std::span<const glm::vec3> points, bool closed, std::span<const int> dominant) {
  const int n = static_cast<int>(points.size());
  validate_curve_points(points);
  for (std::size_t d = 0; d < dominant.size(); ++d) {
    const std::string where = "dominant[" + std::to_string(d) + "]: ";
    if (dominant[d] < 0 || dominant[d] >= n)
      throw InputError(where + "expected a sample index from 0 to " + std::to_string(n - 1) + ", got " +
                       std::to_string(dominant[d]));
    if (d > 0 && dominant[d] <= dominant[d - 1])
      throw InputError(where + "expected indices in strictly increasing order, got " + std::to_string(dominant[d]) +
                       " after " + std::to_string(dominant[d - 1]));
  }
  std::vector<int> indices(dominant.begin(), dominant.end());
  if (closed) {
    if (indices.size() < 2)
      throw InputError("dominant: expected at least 2 dominant points on a closed curve, got " +
                       std::to_string(indices.size()));
  } else {
    if (indices.empty() || indices.front() != 0) indices.insert(indices.begin(), 0);
    if (indices.back() != n - 1) indices.push_back(n - 1);
  }
  return indices;
}

}  // namespace

std::string to_string(ErrorMeasure measure) { return measure == ErrorMeasure::Line ? "line" : "segment"; }

ErrorMeasure parse_error_measure(std::string_view name, const std::string& where) {
  if (name == "line") return ErrorMeasure::Line;
  if (name == "segment") return ErrorMeasure::Segment;
  throw InputError(where + ": expected \"line\" or \"segment\", got \"" + std::string(name) + "\"");
}

DominantPointMetrics dominant_point_metrics(std::span<const glm::vec3> points, bool closed,
                                            std::span<const int> dominant, ErrorMeasure measure) {
  const std::vector<int> indices = validated(points, closed, dominant);
  const int n = static_cast<int>(points.size());
  DominantPointMetrics metrics;
  metrics.points = n;
  metrics.dominant = static_cast<int>(indices.size());
  metrics.compression_ratio = static_cast<double>(n) / metrics.dominant;

  const std::size_t pairs = closed ? indices.size() : indices.size() - 1;
  for (std::size_t d = 0; d < pairs; ++d) {
    const int from = indices[d];
    const int to = d + 1 < indices.size() ? indices[d + 1] : indices.front() + n;  // closed: around the wrap
    const DVec3 a(points[from]), b(points[to % n]);
    for (int j = from + 1; j < to; ++j) {
      const DVec3 p(points[j % n]);
      const double error = measure == ErrorMeasure::Line ? distance_to_line(p, a, b) : distance_to_segment(p, a, b);
      metrics.integral_square_error += error * error;
      metrics.max_error = std::max(metrics.max_error, error);
    }
  }
  const double figure_of_merit = metrics.compression_ratio / metrics.integral_square_error;
  if (metrics.integral_square_error > 0.0 && std::isfinite(figure_of_merit)) metrics.figure_of_merit = figure_of_merit;
  return metrics;
}

}  // namespace crowd::retarget
