#include "engine/viewer/record_layout.h"

#include <algorithm>

namespace crowd::engine::viewer {

RecordLayout record_layout(std::span<const retarget::Character> characters, const retarget::CameraSpec& camera) {
  float min_x = 0.0f, max_z = 0.0f;
  for (const auto& c : characters) {
    min_x = std::min(min_x, c.position.x);
    max_z = std::max(max_z, c.position.z);
  }
  RecordLayout layout;
  layout.model_root = glm::vec3(min_x - 1.5f, 1.4f, max_z + 1.0f);
  layout.camera = camera;
  layout.camera.target = layout.model_root + glm::vec3(0.6f, -0.3f, 0.0f);
  layout.camera.position = layout.camera.target + glm::vec3(0.9f, 0.5f, 3.2f);
  return layout;
}

}  // namespace crowd::engine::viewer
