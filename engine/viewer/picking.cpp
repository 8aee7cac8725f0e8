#include "engine/viewer/picking.h"

#include <algorithm>
#include <cmath>

#include <glm/glm.hpp>

namespace crowd::engine::viewer {

std::optional<float> ray_capsule_hit(const Ray& ray, glm::vec3 a, glm::vec3 b, float radius) {
  // Closest points of the line o + t·d (t ≥ 0) and the segment a + s·(b − a), s in [0, 1].
  const glm::vec3 u = ray.direction, v = b - a, w = ray.origin - a;
  const float uv = glm::dot(u, v), vv = glm::dot(v, v), uw = glm::dot(u, w), vw = glm::dot(v, w);
  const float denominator = vv - uv * uv;  // |u| = 1
  float s = vv > 1e-12f ? std::clamp(denominator > 1e-9f ? (vw - uv * uw) / denominator : 0.0f, 0.0f, 1.0f) : 0.0f;
  float t = std::max(0.0f, glm::dot(a + s * v - ray.origin, u));
  // Re-project s for that t (the clamp of s may have moved the closest point).
  if (vv > 1e-12f) s = std::clamp(glm::dot(ray.origin + t * u - a, v) / vv, 0.0f, 1.0f);
  const glm::vec3 on_segment = a + s * v;
  t = std::max(0.0f, glm::dot(on_segment - ray.origin, u));
  const float distance = glm::length(ray.origin + t * u - on_segment);
  if (distance > radius) return std::nullopt;
  // Back from the closest approach to where the ray enters the sphere at that segment point.
  return std::max(0.0f, t - std::sqrt(std::max(0.0f, radius * radius - distance * distance)));
}

std::optional<int> pick_character(const Ray& ray, const retarget::Scene& scene,
                                  std::span<const retarget::Character> characters,
                                  std::span<const gpu::CharacterGpu> packed, std::span<const glm::vec3> joints_world) {
  std::optional<int> best;
  float best_t = INFINITY;
  for (std::size_t c = 0; c < characters.size() && c < packed.size(); ++c) {
    const auto& skeleton = scene.characters.kinds[static_cast<std::size_t>(characters[c].kind)].skeleton;
    const std::size_t first = packed[c].first_joint;
    if (first + skeleton.joints.size() > joints_world.size()) break;
    for (std::size_t j = 0; j < skeleton.joints.size(); ++j) {
      const int parent = skeleton.joints[j].parent;
      const glm::vec3 end = joints_world[first + j];
      const glm::vec3 start = parent < 0 ? end : joints_world[first + static_cast<std::size_t>(parent)];
      const float radius = skeleton.joint_sphere_radius(static_cast<int>(j)) * characters[c].scale;
      if (const auto t = ray_capsule_hit(ray, start, end, radius); t && *t < best_t) {
        best_t = *t;
        best = static_cast<int>(c);
      }
    }
  }
  return best;
}

}  // namespace crowd::engine::viewer
