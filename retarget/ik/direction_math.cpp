#include "retarget/ik/direction_math.h"

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>

namespace crowd::retarget {

glm::vec3 safe_normalize(glm::vec3 v, glm::vec3 fallback) {
  float length = glm::length(v);
  if (std::isinf(length)) {
    // |v|² overflows float once a component passes ~1.8e19 (an IK target 1e30 away), and v / inf
    // would be the zero vector, not a direction: scaled by its largest component first, every
    // finite v keeps its direction.
    const glm::vec3 magnitude = glm::abs(v);
    const float largest = std::max(magnitude.x, std::max(magnitude.y, magnitude.z));
    if (std::isfinite(largest)) {
      v /= largest;
      length = glm::length(v);
    }
  }
  return length > kMinDirectionLength ? v / length : fallback;
}

glm::vec3 any_perpendicular(glm::vec3 v) {
  const glm::vec3 magnitude = glm::abs(v);
  // The axis least aligned with v gives the best-conditioned cross product.
  glm::vec3 axis(1.0f, 0.0f, 0.0f);
  if (magnitude.y < magnitude.x && magnitude.y <= magnitude.z)
    axis = glm::vec3(0.0f, 1.0f, 0.0f);
  else if (magnitude.z < magnitude.x && magnitude.z < magnitude.y)
    axis = glm::vec3(0.0f, 0.0f, 1.0f);
  const glm::vec3 perpendicular = glm::cross(v, axis);
  // A zero v has every direction perpendicular to it; +X is as good as any.
  return safe_normalize(perpendicular, glm::vec3(1.0f, 0.0f, 0.0f));
}

float angle_between(glm::vec3 a, glm::vec3 b) {
  return std::atan2(glm::length(glm::cross(a, b)), glm::dot(a, b));
}

glm::quat minimal_rotation(glm::vec3 from, glm::vec3 to) {
  // Angle by atan2 and the axis made exactly perpendicular to `from`: the half-way construction
  // (1 + from·to, from × to) loses most of its digits when the directions are nearly opposite
  // (a joint folded back on its bone), which is a pose IK does reach.
  const glm::vec3 cross = glm::cross(from, to);
  const float sine = glm::length(cross);
  const float cosine = glm::dot(from, to);
  glm::vec3 axis;
  if (sine > 1e-7f) {
    axis = safe_normalize(cross - from * glm::dot(from, cross), any_perpendicular(from));
  } else if (cosine > 0.0f) {
    return glm::quat(1.0f, 0.0f, 0.0f, 0.0f);
  } else {
    axis = any_perpendicular(from);
  }
  const float half = 0.5f * std::atan2(sine, cosine);
  return glm::quat(std::cos(half), axis * std::sin(half));
}

glm::vec3 rotate_about(glm::vec3 direction, glm::vec3 axis, float angle) {
  const float c = std::cos(angle);
  const float s = std::sin(angle);
  return direction * c + glm::cross(axis, direction) * s + axis * (glm::dot(axis, direction) * (1.0f - c));
}

}  // namespace crowd::retarget
