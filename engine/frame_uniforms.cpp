#include "engine/frame_uniforms.h"

#include <algorithm>
#include <cmath>

#include "engine/camera.h"

namespace crowd::engine {

void fill_view_and_light(gpu::FrameUniforms& u, const retarget::Scene& scene, const retarget::CameraSpec& camera,
                         VkExtent2D extent) {
  const auto matrices = camera_matrices(camera, static_cast<float>(extent.width) / static_cast<float>(extent.height));
  const auto& light = scene.light;
  const auto& ground = scene.ground;
  u.view = matrices.view;
  u.projection = matrices.projection;
  u.view_projection = matrices.view_projection;
  std::copy(matrices.frustum.begin(), matrices.frustum.end(), u.frustum);
  // w: pixels per unit of tan(angle off the view axis), to turn a sphere's angular size into
  // its projected radius for the level of detail.
  const float pixels_per_tan = static_cast<float>(extent.height) / (2.0f * std::tan(0.5f * camera.fov_y));
  u.camera_position = glm::vec4(camera.position, pixels_per_tan);
  u.light_direction = glm::vec4(glm::normalize(light.direction), light.ambient);
  u.light_color = glm::vec4(light.color, light.intensity);
  u.sky_color = glm::vec4(light.sky_color, 0.0f);
  u.ground_color = glm::vec4(ground.color, ground.size);
  u.grid_color = glm::vec4(ground.grid_color, ground.grid_spacing);
  u.background = glm::vec4(scene.render.background, 0.0f);
  u.lod = glm::vec4(scene.render.lod_pixels, scene.render.lod_distant_pixels, scene.render.lod_mesh_pixels, 0.0f);
}

}  // namespace crowd::engine
