// Fitting a character's target surface to its reach (ReachMode::Fit, retarget/method/target_surface.h):
// the surface is resized and moved on itself, once per character, so that the whole mapped curve
// lies inside the chain's reachable area (retarget/method/reach.h, retarget/method/limited_reach.h) with a
// margin. The shape on the surface is kept: the curve is only scaled (never more than it was) and
// moved, so a long upper arm with a short forearm, a child and a giant all trace the same figure,
// each where and as large as it can.
//
// The fit is a FitTransform of the target, found against the curve's points (every vertex and
// kFitSamplesPerSegment between, each mapped, its height above the surface included), which must
// lie inside the reachable area shrunk by `margin` × its thickness (and angular width) on every
// side:
//   - nothing changes when they already do;
//   - a sphere about the chain root (the scaled copy of a reach-shell curve, or a patch of the
//     chain's own reach sphere): the sphere turns about the root by the smallest angle that
//     brings the points' directions inside the area's band of directions (shrinking the patch
//     about its middle, by bisection, when no turn does), then its radius is scaled so that their
//     distances fit (every distance scales alike; when their spread is wider than the area,
//     their heights above the sphere are flattened as much as needed);
//   - any other surface (a plane, a sphere elsewhere): a similarity of its chart, x ↦ c + s (x −
//     c0) with c0 the middle of the points' chart box: first s = 1, c moving from c0 toward the
//     best spot (the point of the surface nearest the middle of the reachable area in the
//     points' direction) in 16 steps; if none fits, s as large as bisection finds with c at the
//     best spot, the surface's foot point under the root, or between them.
// A curve that fits nowhere keeps the best try; the clamp then catches what is left, and the
// report says how much.
#pragma once
#include <span>
#include <vector>

#include <glm/gtc/quaternion.hpp>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include "retarget/method/grid_mapping.h"
#include "retarget/method/reach.h"
#include "retarget/method/vector_curve.h"

namespace crowd::retarget {

inline constexpr int kFitSamplesPerSegment = 7;

// What the fit did to a target: sphere turn and radius, then a chart similarity and heights.
struct FitTransform {
  glm::quat turn{1.0f, 0.0f, 0.0f, 0.0f};  // about the chain root (spheres about it)
  float radius_factor = 1.0f;             // spheres about the chain root
  float chart_scale = 1.0f;               // s
  glm::vec2 chart_from{0.0f};             // c0 (chart m)
  glm::vec2 chart_to{0.0f};               // c (chart m)
  float height_factor = 1.0f;             // on top of the others
};

struct FitReport {
  bool changed = false;     // the surface was moved or resized
  float scale = 1.0f;       // the curve's size on the surface, relative to before
  float moved = 0.0f;       // m: how far the middle of the mapped curve moved
  int samples = 0;          // curve points checked
  int outside_before = 0;   // of them, outside the reachable area before the fit
  int outside_after = 0;    // after it (0 unless the curve fits nowhere)
};

// The curve's points the fit checks: every vertex and kFitSamplesPerSegment evenly between each
// two (the closing segment of a closed curve included), in the curve's frame.
std::vector<glm::vec3> fit_samples(const VectorCurve& curve);

// The fitted mapping, and in `transform` and `report` what was done. `margin` in [0, 0.45].
GridMapping fit_to_reach(const GridMapping& mapping, std::span<const glm::vec3> samples, const ReachLimits& reach,
                         float margin, FitTransform& transform, FitReport& report);

// `transform` (found for a chain `factor` times smaller or larger: chart lengths scale by it)
// applied to `mapping`: how a crowd reuses one fit for every scaled copy of a chain.
GridMapping apply_fit(const GridMapping& mapping, const FitTransform& transform, float factor);

}  // namespace crowd::retarget
