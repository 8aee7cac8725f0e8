// Record mode (the paper's Fig. 9): whether it is on, Model-1's recorder, the camera to go back to
// when it ends, and the last recording's samples, vectorized vertices and cusps, drawn over
// Model-1 until the next one.
#pragma once
#include <memory>
#include <optional>
#include <vector>

#include <glm/vec3.hpp>

#include "engine/viewer/orbit_camera.h"
#include "retarget/method/curve_recorder.h"

namespace crowd::engine::viewer {

struct RecordingSession {
  bool active = false;
  std::unique_ptr<retarget::CurveRecorder> recorder;
  std::optional<OrbitCamera> camera_before;
  std::vector<glm::vec3> last_samples;   // chain-root frame, the last recording
  std::vector<glm::vec3> last_polyline;  // its vectorized vertices
  std::vector<bool> last_cusps;

  bool recording() const { return active && recorder && recorder->recording(); }
};

}  // namespace crowd::engine::viewer
