// `crowd curve plot`: the raw samples, the cusps, the tangent lines of the fit and the
// vectorized polyline (the paper's Figs. 2, 3 and 6).
#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include <glm/geometric.hpp>

#include "retarget/method/segment_distance.h"
#include "tools/curve_figures.h"
#include "tools/figure_support.h"

namespace crowd::tools {

using namespace figures;

std::vector<int> sorted_indices(std::vector<int> indices) {
  std::sort(indices.begin(), indices.end());
  indices.erase(std::unique(indices.begin(), indices.end()), indices.end());
  return indices;
}

std::string curve_figure(const retarget::RawCurve& raw, const retarget::BuiltVectorCurve& built,
                         const std::string& title, const ReferenceCurve& reference) {
  // 3D curves are flattened into their motion surface's chart; 2D curves are drawn as they are.
  const auto& surface = built.curve.surface;
  const bool flat = raw.dimension == 2;
  const auto at = [&](glm::vec3 p) -> glm::dvec2 {
    if (flat) return {p.x, p.y};
    const glm::vec2 uv = surface.chart(p);
    return {uv.x, uv.y};
  };
  Bounds bounds;
  std::vector<glm::dvec2> samples;
  for (const auto& p : raw.points) {
    samples.push_back(at(p));
    bounds.add(samples.back());
  }
  std::vector<glm::dvec2> polyline;
  for (const auto& v : built.curve.vertices) polyline.push_back(at(v.position));
  std::vector<glm::dvec2> reference_line;
  for (const auto& p : reference.points) {
    reference_line.push_back(at(p));
    bounds.add(reference_line.back());
  }
  // RMS distance of the samples to the reference polyline (in 3D, not in the chart).
  double squares = 0.0;
  const std::size_t segments = reference.points.size() < 2 ? 0 : reference.points.size() - (reference.closed ? 0 : 1);
  for (const auto& p : raw.points) {
    double nearest = std::numeric_limits<double>::infinity();
    for (std::size_t i = 0; i < segments; ++i)
      nearest = std::min(nearest, retarget::distance_to_segment(p, reference.points[i],
                                                                reference.points[(i + 1) % reference.points.size()]));
    squares += nearest * nearest;
  }

  const SvgAxes axes = flat ? SvgAxes{true, "x (m)", "y (m)"}
                            : SvgAxes{true, "u (m, on the " + retarget::to_string(surface.kind) + ")", "v (m)"};
  SvgCanvas svg(1000, 720, bounds.lo, bounds.hi, axes);
  const auto& vec = built.vectorization;
  svg.title(title + ": " + std::to_string(raw.points.size()) + " samples, " + std::to_string(vec.cusps.cusps.size()) +
            " cusps, " + std::to_string(vec.vertices.size()) + " vertices (" + built.curve.parameters.cusp_method +
            ", " + built.curve.parameters.fit_method + ", D = " + format("%.3g", built.curve.parameters.distance) + " m)");
  if (!reference_line.empty()) svg.polyline(reference_line, kReference, reference.closed);
  svg.polyline(samples, kSamples, raw.closed);
  for (const auto& s : samples) svg.dot(s, 1.8, kSampleDots);

  // Fig. 3: each tangent line the fit drew, from its sample on to the next one (where the curve
  // left it by D), and a little beyond.
  const auto& order = vec.playback.order;
  const int n = static_cast<int>(order.size());
  for (std::size_t t = 0; t < vec.tangents.size(); ++t) {
    const auto& tangent = vec.tangents[t];
    if (glm::length(tangent.direction) == 0.0f) continue;
    const int next = t + 1 < vec.tangents.size() ? vec.tangents[t + 1].position : (raw.closed ? n : n - 1);
    const glm::vec3 from = raw.points[static_cast<std::size_t>(order[static_cast<std::size_t>(tangent.position % n)])];
    const glm::vec3 to = raw.points[static_cast<std::size_t>(order[static_cast<std::size_t>(next % n)])];
    const float reach = 1.25f * std::max(glm::dot(to - from, tangent.direction), glm::length(to - from) * 0.5f);
    svg.segment(at(from - 0.1f * reach * tangent.direction), at(from + reach * tangent.direction), kTangents);
  }
  svg.polyline(polyline, kPolyline, raw.closed);
  for (const int cusp : vec.cusps.cusps) {
    const bool turning = std::binary_search(vec.cusps.turning_points.begin(), vec.cusps.turning_points.end(), cusp);
    if (turning)
      svg.marker(samples[static_cast<std::size_t>(cusp)], MarkerShape::Diamond, 6.0, kTurns);
    else
      svg.dot(samples[static_cast<std::size_t>(cusp)], 6.0, kCusps);
  }
  svg.dot(at(raw.points[static_cast<std::size_t>(vec.playback.start())]), 5.0, kStart);
  svg.label(at(raw.points[static_cast<std::size_t>(vec.playback.start())]), "start");
  if (!raw.closed) svg.label(at(raw.points[static_cast<std::size_t>(vec.playback.end())]), "end");
  if (!reference_line.empty()) svg.legend("reference: " + reference.name, kReference);
  svg.legend(segments == 0 ? std::string("samples")
                           : "samples, " + format("%.3g", 1000.0 * std::sqrt(squares / static_cast<double>(raw.points.size()))) +
                                 " mm RMS off it",
             kSamples);
  if (!vec.tangents.empty()) svg.legend("tangent lines of the fit", kTangents);
  svg.legend("vectorized polyline", kPolyline);
  svg.legend("cusps (dominant points)", kCusps, true);
  if (!vec.cusps.turning_points.empty()) svg.legend("turning points", kTurns, MarkerShape::Diamond);
  svg.legend("start", kStart, true);
  return svg.finish();
}

}  // namespace crowd::tools
