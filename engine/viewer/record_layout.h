// Where record mode puts Model-1 and the camera: Model-1's chain root 1.5 m left of the crowd's
// leftmost root and 1 m in front of its front row, at shoulder height (1.4 m); the camera looks
// at its motion plane (the XY plane through the root) nearly square on, the crowd behind it.
// Shared by the viewer and its tests, which script mouse paths in pixels of this view.
#pragma once
#include <span>

#include <glm/vec3.hpp>

#include "retarget/crowd.h"
#include "retarget/scene.h"

namespace crowd::engine::viewer {

struct RecordLayout {
  glm::vec3 model_root{0.0f};  // world
  retarget::CameraSpec camera;
};

// `camera` gives the lens (field of view, clip planes); position and target are replaced.
RecordLayout record_layout(std::span<const retarget::Character> characters, const retarget::CameraSpec& camera);

}  // namespace crowd::engine::viewer
