#include "engine/viewer/picking.h"

#include <algorithm>
#include <cmath>

#include <glm/glm.hpp>

namespace crowd::engine::viewer {

std::optional<float> ray_capsule_hit(const Ray& ray, glm::vec3 a, glm::vec3 b, float radius) {
  // The capsule is the union of a finite cylinder and two spheres: the ray enters it where it
  // first enters any of them (it starts outside; inside counts as a hit at 0).
  const glm::vec3 ba = b - a, oa = ray.origin - a;
  const float baba = glm::dot(ba, ba);
  const float s = baba > 0.0f ? std::clamp(glm::dot(oa, ba) / baba, 0.0f, 1.0f) : 0.0f;
  if (glm::length(oa - s * ba) <= radius) return 0.0f;
  float best = INFINITY;
  const float bard = glm::dot(ba, ray.direction), baoa = glm::dot(ba, oa);
  const float qa = baba - bard * bard;  // 0 when the ray runs along the axis: then only caps
  if (qa > 1e-9f * std::max(baba, 1e-12f)) {
    const float qb = baba * glm::dot(ray.direction, oa) - baoa * bard;
    const float qc = baba * glm::dot(oa, oa) - baoa * baoa - radius * radius * baba;
    const float h = qb * qb - qa * qc;
    if (h >= 0.0f) {
      const float t = (-qb - std::sqrt(h)) / qa;
      const float y = baoa + t * bard;
      if (t >= 0.0f && y > 0.0f && y < baba) best = t;
    }
  }
  for (const glm::vec3 center : {a, b}) {
    const glm::vec3 oc = ray.origin - center;
    const float hb = glm::dot(ray.direction, oc);
    const float h = hb * hb - (glm::dot(oc, oc) - radius * radius);
    if (h < 0.0f) continue;
    const float t = -hb - std::sqrt(h);
    if (t >= 0.0f) best = std::min(best, t);
  }
  if (best == INFINITY) return std::nullopt;
  return best;
}

std::optional<int> pick_character(const Ray& ray, const retarget::Scene& scene,
                                  std::span<const retarget::Character> characters,
                                  std::span<const gpu::CharacterGpu> packed, std::span<const float> bone_scales,
                                  std::span<const glm::vec3> joints_world) {
  std::optional<int> best;
  float best_t = INFINITY;
  for (std::size_t c = 0; c < characters.size() && c < packed.size(); ++c) {
    const auto& skeleton = scene.characters.kinds[static_cast<std::size_t>(characters[c].kind)].skeleton;
    const std::size_t first = packed[c].first_joint;
    if (first + skeleton.joints.size() > joints_world.size() || first + skeleton.joints.size() > bone_scales.size()) break;
    for (std::size_t j = 0; j < skeleton.joints.size(); ++j) {
      const int parent = skeleton.joints[j].parent;
      const glm::vec3 end = joints_world[first + j];
      const glm::vec3 start = parent < 0 ? end : joints_world[first + static_cast<std::size_t>(parent)];
      const float radius = skeleton.joint_sphere_radius(static_cast<int>(j)) * bone_scales[first + j];
      if (const auto t = ray_capsule_hit(ray, start, end, radius); t && *t < best_t) {
        best_t = *t;
        best = static_cast<int>(c);
      }
    }
  }
  return best;
}

}  // namespace crowd::engine::viewer
