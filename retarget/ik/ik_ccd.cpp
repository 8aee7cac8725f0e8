#include "retarget/ik/ik_ccd.h"

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>

#include "retarget/ik/direction_math.h"

namespace crowd::retarget {
namespace {

// Turns joints first + 1 … n about joint `first` so that the effector points at `target`.
void turn_toward(std::span<glm::vec3> positions, std::size_t first, glm::vec3 target) {
  const glm::vec3 pivot = positions[first];
  const glm::vec3 to_effector = positions.back() - pivot;
  const glm::vec3 to_target = target - pivot;
  if (!(glm::length(to_effector) > kMinDirectionLength && glm::length(to_target) > kMinDirectionLength))
    return;
  // glm::normalize squares its argument: for a target past ~1e19 m that overflows, the direction
  // comes out zero and the joint would not turn at all; safe_normalize scales such a vector first.
  const glm::vec3 toward = std::isinf(glm::dot(to_target, to_target)) ? safe_normalize(to_target, glm::vec3(0.0f))
                                                                       : glm::normalize(to_target);
  const glm::quat turn = minimal_rotation(glm::normalize(to_effector), toward);
  for (std::size_t k = first + 1; k < positions.size(); ++k)
    positions[k] = pivot + turn * (positions[k] - pivot);
}

}  // namespace

IkResult solve_ccd(const IkChain& chain, glm::vec3 target, const IkOptions& options,
                   std::span<glm::vec3> positions) {
  const bool limits = ik_detail::has_limits(chain);
  return ik_detail::solve_iteratively(chain, target, options, positions, "solve_ccd", [&](std::span<glm::vec3> p) {
    bool limited = false;
    for (std::size_t joint = chain.bones(); joint-- > 0;) {
      turn_toward(p, joint, target);
      // Without limits only the final re-placement (joint 0) matters: it restores the exact
      // lengths that the rigid turns wear down by rounding.
      if (limits || joint == 0)
        limited = ik_detail::place_outward(chain, p, joint, ik_detail::frame_before(chain, p, joint));
    }
    return limited;
  });
}

}  // namespace crowd::retarget
