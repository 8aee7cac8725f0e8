#include "engine/viewer/record_layout.h"

#include <algorithm>

namespace crowd::engine::viewer {

RecordLayout record_layout(std::span<const retarget::Character> characters, const retarget::CameraSpec& camera) {
  // From the first character, not the origin: a crowd may stand anywhere.
  float max_x = characters.empty() ? 0.0f : characters.front().position.x;
  float max_z = characters.empty() ? 0.0f : characters.front().position.z;
  for (const auto& c : characters) {
    max_x = std::max(max_x, c.position.x);
    max_z = std::max(max_z, c.position.z);
  }
  RecordLayout layout;
  layout.model_root = glm::vec3(max_x + 1.5f, 1.4f, max_z + 1.0f);
  layout.camera = camera;
  // Model-1 right of the view's centre (the HUD sits on the left), the crowd's right flank in
  // the centre and on the left; the plane seen nearly square on.
  layout.camera.target = layout.model_root + glm::vec3(-1.0f, -0.4f, -1.0f);
  layout.camera.position = layout.camera.target + glm::vec3(-0.2f, 1.0f, 4.6f);
  return layout;
}

}  // namespace crowd::engine::viewer
