// The distance from a point to a segment, which the vectorization's guarantee and the metrics'
// segment errors both measure (retarget/method/vectorize.h, retarget/method/dominant_point_metrics.h).
#pragma once
#include <algorithm>

#include <glm/geometric.hpp>
#include <glm/vec3.hpp>

namespace crowd::retarget {

// Distance from p to the segment from a to b (to a when they coincide), in double.
inline double distance_to_segment(glm::dvec3 p, glm::dvec3 a, glm::dvec3 b) {
  const glm::dvec3 ab = b - a;
  const double length2 = glm::dot(ab, ab);
  const double t = length2 > 0.0 ? std::clamp(glm::dot(p - a, ab) / length2, 0.0, 1.0) : 0.0;
  return glm::length(p - (a + t * ab));
}

}  // namespace crowd::retarget
