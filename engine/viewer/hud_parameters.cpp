#include "engine/viewer/hud_parameters.h"

namespace crowd::engine::viewer {

HudParameters HudParameters::from_scene(const retarget::Scene& scene) {
  HudParameters p;
  const auto& parameters = scene.motion.curve.parameters;
  if (parameters.k > 0) p.k = parameters.k;
  if (parameters.threshold > 0.0f) p.threshold = parameters.threshold;
  if (parameters.distance > 0.0f) p.distance = parameters.distance;
  if (!scene.overlays.characters.empty()) {
    p.show_stored = scene.overlays.stored_curve;
    p.show_mapped = scene.overlays.mapped_curve;
    p.show_grids = scene.overlays.surface_grid;
    p.show_cusps = scene.overlays.cusps;
    p.show_reach = scene.overlays.reach_spheres;
  }
  return p;
}

retarget::VectorCurveOptions HudParameters::vectorize_options() const {
  retarget::VectorCurveOptions options;
  options.vectorize.chord_ratio.k = k;
  options.vectorize.chord_ratio.threshold = threshold;
  options.vectorize.distance = distance;
  return options;
}

}  // namespace crowd::engine::viewer
