// Reachability clamp (paper IV.B). The shell bounds are the classic ones for a chain of
// revolute/spherical joints without limits; reach.h states the contract.
#include "retarget/method/reach.h"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <string>

#include <glm/geometric.hpp>

#include "retarget/ik/direction_math.h"
#include "retarget/scene/input_error.h"
#include "retarget/method/finite.h"

namespace crowd::retarget {

ReachLimits chain_reach(std::span<const float> bone_lengths, glm::vec3 root) {
  if (bone_lengths.empty()) throw InputError("reach: the chain has no bones");
  if (!finite(root)) throw InputError("reach: root: expected finite coordinates");
  double total = 0.0;
  double longest = 0.0;
  for (std::size_t i = 0; i < bone_lengths.size(); ++i) {
    const float length = bone_lengths[i];
    if (!std::isfinite(length) || length < 0.0f)
      throw InputError("reach: bone_lengths[" + std::to_string(i) + "]: expected a finite length >= 0 m, got " +
                       std::to_string(length));
    total += length;
    longest = std::max(longest, static_cast<double>(length));
  }
  ReachLimits limits;
  limits.root = root;
  limits.max_reach = static_cast<float>(total);
  limits.min_reach = std::min(limits.max_reach, static_cast<float>(std::max(0.0, 2.0 * longest - total)));
  return limits;
}

namespace {

// The angle between unit `direction` and the sector's axis, in double.
double cone_angle(glm::dvec3 direction, const ReachLimits& limits) {
  const glm::dvec3 axis(limits.axis);
  return std::atan2(glm::length(glm::cross(direction, axis)), glm::dot(direction, axis));
}

// The unit direction in the plane of the axis and `direction`, `angle` from the axis.
glm::dvec3 at_angle(glm::dvec3 direction, const ReachLimits& limits, double angle) {
  const glm::dvec3 axis(limits.axis);
  glm::dvec3 side = direction - axis * glm::dot(axis, direction);
  if (glm::length(side) < 1e-12) {
    const glm::dvec3 fallback(limits.fallback_direction);
    side = fallback - axis * glm::dot(axis, fallback);
  }
  if (glm::length(side) < 1e-12) side = glm::dvec3(any_perpendicular(limits.axis));
  return axis * std::cos(angle) + glm::normalize(side) * std::sin(angle);
}

}  // namespace

bool within_reach(glm::vec3 point, const ReachLimits& limits) {
  const glm::dvec3 offset = glm::dvec3(point) - glm::dvec3(limits.root);
  const double distance = glm::length(offset);
  if (distance > limits.max_reach * (1.0 + kReachTolerance) || distance < limits.min_reach * (1.0 - kReachTolerance))
    return false;
  if (!limits_directions(limits)) return true;
  const double angle = cone_angle(distance > 0.0 ? offset / distance : glm::dvec3(limits.fallback_direction), limits);
  return angle <= static_cast<double>(limits.max_angle) + kConeTolerance &&
         angle >= static_cast<double>(limits.min_angle) - kConeTolerance;
}

bool limits_directions(const ReachLimits& limits) {
  return limits.max_angle < kAllDirections || limits.min_angle > 0.0f;
}

ReachLimits shrunk_reach(const ReachLimits& limits, float fraction) {
  ReachLimits inner = limits;
  const float thickness = limits.max_reach - limits.min_reach;
  inner.min_reach += fraction * thickness;
  inner.max_reach -= fraction * thickness;
  const float width = limits.max_angle - limits.min_angle;
  if (limits.min_angle > 0.0f) inner.min_angle += fraction * width;
  if (limits.max_angle < kAllDirections) inner.max_angle -= fraction * width;
  return inner;
}

ReachLimits scaled_reach(const ReachLimits& limits, float factor) {
  ReachLimits scaled = limits;
  scaled.min_reach *= factor;
  scaled.max_reach *= factor;
  return scaled;
}

bool clamp_to_reach(glm::vec3& point, const ReachLimits& limits) {
  // Double so that the squared length of any finite float offset neither overflows nor
  // underflows to 0 for a point that is not at the root.
  const glm::dvec3 offset = glm::dvec3(point) - glm::dvec3(limits.root);
  const double distance = glm::length(offset);
  const double max_reach = limits.max_reach;
  const double min_reach = limits.min_reach;
  glm::dvec3 direction = distance > 0.0 ? offset / distance : glm::dvec3(limits.fallback_direction);
  bool moved = false;
  if (limits_directions(limits)) {
    const double angle = cone_angle(direction, limits);
    if (angle > static_cast<double>(limits.max_angle) + kConeTolerance) {
      direction = at_angle(direction, limits, limits.max_angle);
      moved = true;
    } else if (angle < static_cast<double>(limits.min_angle) - kConeTolerance) {
      direction = at_angle(direction, limits, limits.min_angle);
      moved = true;
    }
  }
  double bound = distance;
  if (distance > max_reach * (1.0 + kReachTolerance)) {
    bound = max_reach;
    moved = true;
  } else if (distance < min_reach * (1.0 - kReachTolerance)) {
    bound = min_reach;
    moved = true;
  }
  if (!moved) return false;
  point = glm::vec3(glm::dvec3(limits.root) + bound * direction);
  return true;
}

float clamp_to_reach(std::span<glm::vec3> points, const ReachLimits& limits) {
  if (points.empty()) return 0.0f;
  std::size_t moved = 0;
  for (glm::vec3& point : points)
    if (clamp_to_reach(point, limits)) ++moved;
  return static_cast<float>(static_cast<double>(moved) / static_cast<double>(points.size()));
}

}  // namespace crowd::retarget
