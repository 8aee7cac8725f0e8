// Where record mode puts Model-1 and the camera: Model-1's chain root 1.5 m right of the crowd's
// rightmost root and 1 m in front of its front row, at shoulder height (1.4 m); the camera looks
// at its motion plane (the XY plane through the root) nearly square on, Model-1 right of the
// view's centre (clear of the HUD) and the crowd beside it.
// Shared by the viewer and its tests, which script mouse paths in pixels of this view.
#pragma once
#include <span>

#include <glm/vec3.hpp>

#include "retarget/scene/crowd.h"
#include "retarget/scene/scene.h"

namespace crowd::engine::viewer {

struct RecordLayout {
  glm::vec3 model_root{0.0f};  // world
  retarget::CameraSpec camera;
};

// `camera` gives the lens (field of view, clip planes); position and target are replaced.
RecordLayout record_layout(std::span<const retarget::Character> characters, const retarget::CameraSpec& camera);

}  // namespace crowd::engine::viewer
