// Click to pick: the character whose bone capsule the ray through the cursor meets first.
// CPU work on the joints read back from the GPU, done once per click.
#pragma once
#include <optional>
#include <span>

#include <glm/vec3.hpp>

#include "engine/viewer/orbit_camera.h"
#include "retarget/scene/crowd.h"
#include "retarget/scene/scene.h"
#include "shaders/shared/gpu_types.h"

namespace crowd::engine::viewer {

// Distance along `ray` (unit direction) to where it first enters the capsule of segment a–b and
// `radius`, exactly (cylinder and both spherical caps); 0 from inside; nullopt when it misses.
std::optional<float> ray_capsule_hit(const Ray& ray, glm::vec3 a, glm::vec3 b, float radius);

// The index of the nearest character hit. `joints_world` holds every character's joints and
// `bone_scales` their bone scale factors (both from packed[c].first_joint on, in its kind's
// skeleton order): a bone's capsule has its joint's radius times that factor, as drawn.
std::optional<int> pick_character(const Ray& ray, const retarget::Scene& scene,
                                  std::span<const retarget::Character> characters,
                                  std::span<const gpu::CharacterGpu> packed, std::span<const float> bone_scales,
                                  std::span<const glm::vec3> joints_world);

}  // namespace crowd::engine::viewer
