// What the HUD's widgets edit, apart from playback: the overlay toggles, the paper's
// vectorization parameters (k, threshold, D), the requested character count, and the
// distributions while a slider drags them (the scene changes only on release). Starts from the
// scene's own values.
#pragma once
#include <optional>
#include <vector>

#include "retarget/method/vector_curve_builder.h"
#include "retarget/scene/scene.h"

namespace crowd::engine::viewer {

struct HudParameters {
  bool show_stored = true, show_cusps = true, show_mapped = true, show_grids = true, show_reach = false;
  int k = 3;
  float threshold = 0.25f;
  float distance = 0.02f;  // D (m)
  int requested_count = 0;
  struct DistributionEdit {
    retarget::Distribution scale;
    std::vector<retarget::LimbGroup> limbs;
  };
  std::optional<DistributionEdit> distributions;

  // The scene's vectorization parameters where it states them, and its overlay toggles when it
  // names overlay characters.
  static HudParameters from_scene(const retarget::Scene& scene);
  // The vectorization the HUD's k, threshold and D ask for.
  retarget::VectorCurveOptions vectorize_options() const;
};

}  // namespace crowd::engine::viewer
