// Click to pick: the character whose bone capsule the ray through the cursor meets first.
// CPU work on the joints read back from the GPU, done once per click.
#pragma once
#include <optional>
#include <span>

#include <glm/vec3.hpp>

#include "engine/viewer/orbit_camera.h"
#include "retarget/crowd.h"
#include "retarget/scene.h"
#include "shaders/shared/gpu_types.h"

namespace crowd::engine::viewer {

// Distance along `ray` to where it first enters the capsule (segment a–b, radius r), or nullopt.
// Conservative at the caps: the closest approach of the ray to the segment decides.
std::optional<float> ray_capsule_hit(const Ray& ray, glm::vec3 a, glm::vec3 b, float radius);

// The index of the nearest character hit. `joints_world` holds every character's joints
// (packed[c].first_joint onward, its kind's skeleton order).
std::optional<int> pick_character(const Ray& ray, const retarget::Scene& scene,
                                  std::span<const retarget::Character> characters,
                                  std::span<const gpu::CharacterGpu> packed, std::span<const glm::vec3> joints_world);

}  // namespace crowd::engine::viewer
