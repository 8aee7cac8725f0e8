#include "retarget/scene/skeleton_geometry.h"

#include <algorithm>

#include <glm/geometric.hpp>

namespace crowd::retarget {

namespace {
// Bones meeting at a joint at less than this angle count as one line: the coarse level of
// detail draws them as one capsule.
constexpr float kCollinearCosine = 0.94f;  // about 20°
}  // namespace

std::vector<bool> coarse_level_joints(const Skeleton& skeleton, std::span<const DriveSpec> drives) {
  const std::size_t n = skeleton.joints.size();
  std::vector<int> children(n, 0), only_child(n, -1);
  for (std::size_t j = 1; j < n; ++j) {
    const auto p = static_cast<std::size_t>(skeleton.joints[j].parent);
    ++children[p];
    only_child[p] = static_cast<int>(j);
  }
  std::vector<bool> kept(n, false);
  for (const auto& drive : drives)
    for (const int j : skeleton.chains[static_cast<std::size_t>(drive.chain)].joints) kept[static_cast<std::size_t>(j)] = true;
  for (std::size_t j = 0; j < n; ++j) {
    if (j == 0 || children[j] != 1) {
      kept[j] = true;
      continue;
    }
    const glm::vec3 in = skeleton.joints[j].rest_offset;
    const glm::vec3 out = skeleton.joints[static_cast<std::size_t>(only_child[j])].rest_offset;
    const float li = glm::length(in), lo = glm::length(out);
    if (li <= 0.0f || lo <= 0.0f || glm::dot(in, out) < kCollinearCosine * li * lo) kept[j] = true;
  }
  return kept;
}

Silhouette rest_silhouette(const Skeleton& skeleton) {
  const auto rest = skeleton.rest_positions();
  float bottom = 1e30f, top = -1e30f, widest = 0.0f;
  for (std::size_t j = 0; j < rest.size(); ++j) {
    const float r = std::max(skeleton.joints[j].radius, skeleton.joint_sphere_radius(static_cast<int>(j)));
    bottom = std::min(bottom, rest[j].y - r);
    top = std::max(top, rest[j].y + r);
    widest = std::max(widest, r);
  }
  return {std::max(bottom, 0.0f), top, widest};
}

glm::vec4 character_bounds(const Scene& scene, const CrowdMotion& motion,
                           const Character& character) {
  return character_bounds(scene, motion, character, character_proportions(scene.characters, character));
}

glm::vec4 character_bounds(const Scene& scene, const CrowdMotion& motion,
                           const Character& character, const Proportions& proportions) {
  const auto& kind = scene.characters.kinds[static_cast<std::size_t>(character.kind)];
  const auto& skeleton = kind.skeleton;
  const std::vector<glm::vec3> rest = skeleton.rest_positions(proportions);
  float widest = 0.0f;
  for (std::size_t j = 0; j < rest.size(); ++j)
    widest = std::max({widest, skeleton.joints[j].radius * proportions.bone_scale[j],
                       skeleton.joint_sphere_radius(static_cast<int>(j)) * proportions.bone_scale[j]});
  struct Ball {
    glm::vec3 center;
    float radius;
  };
  std::vector<Ball> balls;
  for (const glm::vec3& p : rest) balls.push_back({p, 0.0f});
  for (const auto& drive : motion.drives(character.kind)) {
    const auto& chain = skeleton.chains[static_cast<std::size_t>(drive.chain)];
    float reach = 0.0f;
    for (const float l : skeleton.chain_bone_lengths(chain, proportions)) reach += l;
    balls.push_back({rest[static_cast<std::size_t>(chain.joints.front())], reach});
  }
  glm::vec3 lo(1e30f), hi(-1e30f);
  for (const Ball& b : balls) {
    lo = glm::min(lo, b.center - b.radius);
    hi = glm::max(hi, b.center + b.radius);
  }
  const glm::vec3 center = 0.5f * (lo + hi);
  float radius = 0.0f;
  for (const Ball& b : balls) radius = std::max(radius, glm::length(b.center - center) + b.radius);
  return {center, radius + widest};
}

}  // namespace crowd::retarget
