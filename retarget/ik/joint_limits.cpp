#include "retarget/ik/joint_limits.h"

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>

#include "retarget/ik/direction_math.h"

namespace crowd::retarget {
namespace {

constexpr float kPi = 3.14159265358979f;

// The hinge plane's basis: `reference` is θ = 0 (the rest direction made perpendicular to the
// axis), `side` is θ = π/2. The axis is normalised again here so that a limit built by hand
// with a slightly non-unit axis still yields unit directions.
struct HingeBasis {
  glm::vec3 axis;
  glm::vec3 reference;
  glm::vec3 side;
};

HingeBasis hinge_basis(glm::vec3 axis, glm::vec3 rest_direction) {
  HingeBasis basis;
  basis.axis = safe_normalize(axis, glm::vec3(0.0f, 1.0f, 0.0f));
  basis.reference = safe_normalize(rest_direction - basis.axis * glm::dot(basis.axis, rest_direction),
                                   any_perpendicular(basis.axis));
  basis.side = glm::cross(basis.axis, basis.reference);
  return basis;
}

// |a - b| measured around the circle, in [0, π].
float circular_distance(float a, float b) {
  const float d = std::fmod(std::fabs(a - b), 2.0f * kPi);
  return d > kPi ? 2.0f * kPi - d : d;
}

LimitedDirection apply_hinge(const JointLimit& limit, glm::vec3 rest_direction, glm::vec3 direction) {
  const HingeBasis basis = hinge_basis(limit.axis, rest_direction);
  const glm::vec3 in_plane = direction - basis.axis * glm::dot(basis.axis, direction);
  float angle;
  if (glm::length(in_plane) <= kMinDirectionLength) {
    // Along the axis every direction of the plane is equally near; the one closest to rest is
    // the natural, deterministic choice.
    angle = std::min(std::max(0.0f, limit.min_angle), limit.max_angle);
  } else {
    angle = std::atan2(glm::dot(in_plane, basis.side), glm::dot(in_plane, basis.reference));
    if (angle < limit.min_angle || angle > limit.max_angle)
      angle = circular_distance(angle, limit.min_angle) <= circular_distance(angle, limit.max_angle)
                  ? limit.min_angle
                  : limit.max_angle;
  }
  LimitedDirection result;
  result.direction = basis.reference * std::cos(angle) + basis.side * std::sin(angle);
  result.active = angle_between(direction, result.direction) > kLimitSlack;
  return result;
}

LimitedDirection apply_cone(const JointLimit& limit, glm::vec3 rest_direction, glm::vec3 direction) {
  const glm::vec3 axis = safe_normalize(limit.axis, glm::vec3(0.0f, 1.0f, 0.0f));
  const float angle = angle_between(direction, axis);
  if (angle <= limit.max_angle) return {direction, false};
  // Swing back toward the axis along the great circle through the direction; exactly opposite
  // the axis that circle is undefined, and the one through the rest direction stands in.
  const glm::vec3 rest_side =
      safe_normalize(rest_direction - axis * glm::dot(axis, rest_direction), any_perpendicular(axis));
  const glm::vec3 side = safe_normalize(direction - axis * glm::dot(axis, direction), rest_side);
  LimitedDirection result;
  result.direction = axis * std::cos(limit.max_angle) + side * std::sin(limit.max_angle);
  result.active = angle - limit.max_angle > kLimitSlack;
  return result;
}

}  // namespace

LimitedDirection apply_joint_limit(const JointLimit& limit, glm::vec3 rest_direction, glm::vec3 direction) {
  switch (limit.kind) {
    case LimitKind::Hinge:
      return apply_hinge(limit, rest_direction, direction);
    case LimitKind::Cone:
      return apply_cone(limit, rest_direction, direction);
    case LimitKind::None:
      break;
  }
  return {direction, false};
}

float hinge_angle(glm::vec3 axis, glm::vec3 rest_direction, glm::vec3 direction) {
  const HingeBasis basis = hinge_basis(axis, rest_direction);
  const glm::vec3 in_plane = direction - basis.axis * glm::dot(basis.axis, direction);
  if (glm::length(in_plane) <= kMinDirectionLength) return 0.0f;
  return std::atan2(glm::dot(in_plane, basis.side), glm::dot(in_plane, basis.reference));
}

float hinge_plane_deviation(glm::vec3 axis, glm::vec3 direction) {
  const glm::vec3 unit_axis = safe_normalize(axis, glm::vec3(0.0f, 1.0f, 0.0f));
  const float along = glm::dot(unit_axis, direction);
  return std::atan2(std::fabs(along), glm::length(direction - unit_axis * along));
}

}  // namespace crowd::retarget
