#include "retarget/ik/ik_chain.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <glm/geometric.hpp>

#include "retarget/ik/direction_math.h"

namespace crowd::retarget {
namespace {

const glm::vec3 kUp(0.0f, 1.0f, 0.0f);

// The unit direction of bone i in the current pose, or `fallback` when the bone has no length.
glm::vec3 bone_direction(std::span<const glm::vec3> positions, std::size_t i, glm::vec3 fallback) {
  return safe_normalize(positions[i + 1] - positions[i], fallback);
}

// G_i from G_{i-1} and bone i's current world direction; renormalised so that a long chain
// does not drift away from unit quaternions.
glm::quat next_frame(glm::quat frame, glm::vec3 rest_direction, glm::vec3 world_direction) {
  const glm::vec3 local = glm::conjugate(frame) * world_direction;
  return glm::normalize(frame * minimal_rotation(rest_direction, local));
}

}  // namespace

std::string to_string(IkStatus status) {
  switch (status) {
    case IkStatus::Reached:
      return "reached";
    case IkStatus::OutOfReach:
      return "out_of_reach";
    case IkStatus::Limited:
      return "limited";
    case IkStatus::IterationCap:
      return "iteration_cap";
  }
  return "unknown";
}

void chain_rotations(const IkChain& chain, std::span<const glm::vec3> positions, std::span<glm::quat> local,
                     std::span<glm::quat> global) {
  ik_detail::check_sizes(chain, positions, "chain_rotations");
  if (local.size() != positions.size() || global.size() != positions.size())
    throw std::invalid_argument("chain_rotations: expected rotation spans of " +
                                std::to_string(positions.size()) + " entries, got " +
                                std::to_string(local.size()) + " and " + std::to_string(global.size()));
  glm::quat frame = chain.root_frame;
  for (std::size_t i = 0; i < chain.bones(); ++i) {
    const glm::vec3 offset = positions[i + 1] - positions[i];
    if (glm::length(offset) > kMinDirectionLength) {
      const glm::vec3 seen_from_parent = glm::conjugate(frame) * glm::normalize(offset);
      local[i] = minimal_rotation(chain.rest_directions[i], seen_from_parent);
    } else {
      local[i] = glm::quat(1.0f, 0.0f, 0.0f, 0.0f);
    }
    frame = glm::normalize(frame * local[i]);
    global[i] = frame;
  }
  local[chain.bones()] = glm::quat(1.0f, 0.0f, 0.0f, 0.0f);
  global[chain.bones()] = frame;
}

IkChain ChainRig::view(glm::quat root_frame) const {
  return IkChain{lengths, rest_directions, limits, root_frame};
}

ChainRig make_chain_rig(const Skeleton& skeleton, const Chain& chain, const Proportions& proportions) {
  const std::vector<glm::vec3> positions = skeleton.rest_positions(proportions);
  ChainRig rig;
  rig.lengths = skeleton.chain_bone_lengths(chain, proportions);
  for (std::size_t i = 0; i < chain.joints.size(); ++i) {
    const auto joint = static_cast<std::size_t>(chain.joints[i]);
    rig.rest_positions.push_back(positions.at(joint));
    if (i + 1 == chain.joints.size()) break;
    // Rest rotations are identity, so the parent frame at rest is the character's and the rest
    // direction is the next joint's offset.
    const auto next = static_cast<std::size_t>(chain.joints[i + 1]);
    rig.rest_directions.push_back(safe_normalize(skeleton.joints.at(next).rest_offset, kUp));
    rig.limits.push_back(skeleton.joints[joint].limit);
  }
  return rig;
}

namespace ik_detail {

void check_sizes(const IkChain& chain, std::span<const glm::vec3> positions, const char* solver) {
  const std::size_t n = chain.bones();
  if (n == 0 || positions.size() != n + 1 || chain.rest_directions.size() != n ||
      (!chain.limits.empty() && chain.limits.size() != n))
    throw std::invalid_argument(
        std::string(solver) + ": a chain of n >= 1 bones needs n + 1 positions, n rest " +
        "directions and n or no limits; got " + std::to_string(n) + " lengths, " +
        std::to_string(positions.size()) + " positions, " + std::to_string(chain.rest_directions.size()) +
        " rest directions, " + std::to_string(chain.limits.size()) + " limits");
}

bool has_limits(const IkChain& chain) {
  return std::any_of(chain.limits.begin(), chain.limits.end(),
                     [](const JointLimit& limit) { return limit.kind != LimitKind::None; });
}

glm::quat frame_before(const IkChain& chain, std::span<const glm::vec3> positions, std::size_t first) {
  glm::quat frame = chain.root_frame;
  for (std::size_t i = 0; i < first; ++i) {
    const glm::vec3 rest_world = frame * chain.rest_directions[i];
    frame = next_frame(frame, chain.rest_directions[i], bone_direction(positions, i, rest_world));
  }
  return frame;
}

bool place_outward(const IkChain& chain, std::span<glm::vec3> positions, std::size_t first, glm::quat frame) {
  bool limited = false;
  for (std::size_t i = first; i < chain.bones(); ++i) {
    const glm::vec3 rest = chain.rest_directions[i];
    glm::vec3 local = glm::conjugate(frame) * bone_direction(positions, i, frame * rest);
    if (!chain.limits.empty() && chain.limits[i].kind != LimitKind::None) {
      const LimitedDirection clamped = apply_joint_limit(chain.limits[i], rest, local);
      limited = limited || clamped.active;
      local = clamped.direction;
    }
    positions[i + 1] = positions[i] + (frame * local) * chain.lengths[i];
    frame = glm::normalize(frame * minimal_rotation(rest, local));
  }
  return limited;
}

void stretch_toward(const IkChain& chain, std::span<glm::vec3> positions, glm::vec3 target) {
  const glm::vec3 root = positions[0];
  const glm::vec3 fallback =
      safe_normalize(positions[chain.bones()] - root, chain.root_frame * chain.rest_directions[0]);
  const glm::vec3 direction = safe_normalize(target - root, fallback);
  for (std::size_t i = 0; i < chain.bones(); ++i)
    positions[i + 1] = positions[i] + direction * chain.lengths[i];
}

void bend_if_straight(const IkChain& chain, std::span<glm::vec3> positions, glm::vec3 target) {
  constexpr float kStraightFraction = 1e-4f;
  constexpr float kBendFraction = 0.1f;
  const std::size_t n = chain.bones();
  const float reach = chain_reach(chain.lengths).max_reach;
  const glm::vec3 root = positions[0];
  if (n < 2 || !(glm::length(target - root) < reach * (1.0f - kStraightFraction))) return;
  // The chain's line: through the root and the farthest joint from it.
  glm::vec3 farthest = root;
  for (const glm::vec3& p : positions)
    if (glm::length(p - root) > glm::length(farthest - root)) farthest = p;
  const glm::vec3 line = safe_normalize(farthest - root, safe_normalize(target - root, glm::vec3(0.0f)));
  const float slack = kStraightFraction * reach;
  const auto off_line = [&](glm::vec3 p) {
    const glm::vec3 v = p - root;
    return glm::length(v - line * glm::dot(v, line));
  };
  if (off_line(target) > slack) return;
  for (const glm::vec3& p : positions)
    if (off_line(p) > slack) return;
  const glm::vec3 axis_line = line == glm::vec3(0.0f) ? chain.root_frame * chain.rest_directions[0] : line;
  glm::vec3 side = any_perpendicular(axis_line);
  // An arc turns every inner joint toward -side; an inner hinge must turn within its plane and
  // range, so it picks the side: the one that gives it the larger part of its range.
  for (std::size_t j = 1; j < n && !chain.limits.empty(); ++j) {
    const JointLimit& limit = chain.limits[j];
    if (limit.kind != LimitKind::Hinge) continue;
    const glm::vec3 turn = glm::cross(frame_before(chain, positions, j) * limit.axis, axis_line);
    if (!(glm::length(turn) > kMinDirectionLength)) continue;
    side = glm::normalize(turn) * (limit.max_angle >= -limit.min_angle ? -1.0f : 1.0f);
    break;
  }
  for (std::size_t i = 1; i < n; ++i) {
    const float arc = std::sin(3.14159265f * static_cast<float>(i) / static_cast<float>(n));
    positions[i] += side * (kBendFraction * reach * arc);
  }
}

IkStatus classify(float error, float tolerance, float target_distance, const ReachLimits& reach,
                  bool limited) {
  if (error <= tolerance) return IkStatus::Reached;
  if (target_distance > reach.max_reach || target_distance < reach.min_reach) return IkStatus::OutOfReach;
  return limited ? IkStatus::Limited : IkStatus::IterationCap;
}

}  // namespace ik_detail
}  // namespace crowd::retarget
