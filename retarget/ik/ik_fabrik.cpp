#include "retarget/ik/ik_fabrik.h"

#include <algorithm>

#include <glm/geometric.hpp>

#include "retarget/ik/direction_math.h"

namespace crowd::retarget {
namespace {

// The inward pass: the effector onto the target, then each joint onto the line toward its old
// position at its bone's length from the joint beyond it. Where that bone has a limit, the joint
// is moved so that the limit holds against the parent bone it would form with the old position
// of the joint before it (see the header); positions[0 … i] are still old when joint i is placed.
void place_inward(const IkChain& chain, std::span<glm::vec3> positions, glm::vec3 target) {
  const std::size_t n = chain.bones();
  const glm::vec3 root = positions[0];
  positions[n] = target;
  for (std::size_t i = n; i-- > 0;) {
    // A joint that coincides with the one beyond it keeps no direction; the way back to the
    // root is the natural one (and, failing that, the bone's rest direction reversed).
    const glm::vec3 fallback =
        safe_normalize(positions[i + 1] - root, chain.root_frame * chain.rest_directions[i]);
    glm::vec3 direction = safe_normalize(positions[i + 1] - positions[i], fallback);
    if (i > 0 && !chain.limits.empty() && chain.limits[i].kind != LimitKind::None) {
      const glm::vec3 candidate = positions[i + 1] - direction * chain.lengths[i];
      const glm::quat grandparent = ik_detail::frame_before(chain, positions, i - 1);
      const glm::vec3 parent_rest = chain.rest_directions[i - 1];
      const glm::vec3 parent_bone = safe_normalize(candidate - positions[i - 1], grandparent * parent_rest);
      const glm::quat parent = glm::normalize(
          grandparent * minimal_rotation(parent_rest, glm::conjugate(grandparent) * parent_bone));
      const LimitedDirection allowed =
          apply_joint_limit(chain.limits[i], chain.rest_directions[i], glm::conjugate(parent) * direction);
      if (allowed.active) direction = parent * allowed.direction;
    }
    positions[i] = positions[i + 1] - direction * chain.lengths[i];
  }
}

}  // namespace

IkResult solve_fabrik(const IkChain& chain, glm::vec3 target, const IkOptions& options,
                      std::span<glm::vec3> positions) {
  const glm::vec3 root = positions.empty() ? glm::vec3(0.0f) : positions[0];
  return ik_detail::solve_iteratively(chain, target, options, positions, "solve_fabrik", [&](std::span<glm::vec3> p) {
    place_inward(chain, p, target);
    p[0] = root;  // the root never moves
    return ik_detail::place_outward(chain, p, 0, chain.root_frame);
  });
}

}  // namespace crowd::retarget
