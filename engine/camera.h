// Camera matrices for Vulkan: right-handed view looking down -Z, clip space y down, depth 0..1.
#pragma once
#include <array>

#include <glm/glm.hpp>

#include "retarget/scene/scene.h"

namespace crowd::engine {

struct CameraMatrices {
  glm::mat4 view{1.0f};
  glm::mat4 projection{1.0f};
  glm::mat4 view_projection{1.0f};
  std::array<glm::vec4, 6> frustum{};  // world-space planes, normals point inside, unit length
};

CameraMatrices camera_matrices(const retarget::CameraSpec& camera, float aspect);

// True if the sphere is at least partly inside all six planes.
bool sphere_in_frustum(const std::array<glm::vec4, 6>& frustum, glm::vec3 center, float radius);

}  // namespace crowd::engine
