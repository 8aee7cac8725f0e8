#include "retarget/method/vector_curve_builder.h"

#include "retarget/method/grid_mapping.h"

namespace crowd::retarget {

BuiltVectorCurve build_vector_curve(const RawCurve& raw, const VectorCurveOptions& options) {
  BuiltVectorCurve built;
  built.vectorization = vectorize(raw, options.vectorize);
  VectorCurve& curve = built.curve;
  curve.dimension = raw.dimension;
  curve.closed = raw.closed;
  curve.vertices = vector_vertices(raw, built.vectorization);
  curve.start = 0;  // vertices are stored in playback order from e_start
  curve.end = static_cast<int>(curve.vertices.size()) - 1;
  curve.period = raw.closed ? built.vectorization.playback.period : 0.0f;
  curve.model = raw.model;
  curve.parameters = recorded_parameters(options.vectorize);
  // Every raw sample informs the surface and the grid, not only the vertices: the fit is better
  // conditioned, and the grid covers the whole captured region.
  curve.surface = fit_motion_surface(raw.points, raw.dimension, glm::vec3(0.0f), options.surface);
  curve.grid = fit_source_grid(curve.surface, raw.points, options.grid_rows, options.grid_columns, options.grid_margin);
  return built;
}

}  // namespace crowd::retarget
