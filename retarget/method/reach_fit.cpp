// Fitting a target to the reach (reach_fit.h says what is tried, in which order). Every
// candidate is judged the same way: the curve's sample points mapped through the candidate
// mapping, each inside the shrunk reachable area or not.
#include "retarget/method/reach_fit.h"

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>

#include "retarget/ik/direction_math.h"

namespace crowd::retarget {
namespace {

constexpr float kPi = 3.14159265358979f;
constexpr int kTurnSteps = 90;       // the turn is tried in steps of 2°, either way
constexpr int kBisections = 14;
constexpr int kShiftSteps = 16;

int count_outside(const GridMapping& mapping, std::span<const glm::vec3> samples, const ReachLimits& limits) {
  int outside = 0;
  for (const glm::vec3& p : samples)
    if (!within_reach(map_point(mapping, p), limits)) ++outside;
  return outside;
}

glm::vec3 centroid(const GridMapping& mapping, std::span<const glm::vec3> samples) {
  glm::dvec3 sum(0.0);
  for (const glm::vec3& p : samples) sum += glm::dvec3(map_point(mapping, p));
  return glm::vec3(sum / static_cast<double>(std::max<std::size_t>(samples.size(), 1)));
}

bool about_root(const MotionSurface& surface, const ReachLimits& reach) {
  return surface.kind == SurfaceKind::Sphere && glm::length(surface.center - reach.root) <= 1e-6f * surface.radius;
}

// The angle of unit `d` from the band's axis.
float polar(glm::vec3 d, const ReachLimits& reach) { return angle_between(d, reach.axis); }

// The smallest turn (about the axis carrying the points' mean direction toward the band's axis)
// that brings every direction into the band, or nothing.
bool find_turn(const std::vector<glm::vec3>& directions, const ReachLimits& inner, glm::quat& turn) {
  glm::vec3 mean(0.0f);
  for (const glm::vec3& d : directions) mean += d;
  mean = safe_normalize(mean, inner.axis);
  const glm::vec3 axis = safe_normalize(glm::cross(mean, inner.axis), any_perpendicular(mean));
  for (int step = 0; step <= kTurnSteps; ++step) {
    for (const float sign : {1.0f, -1.0f}) {
      if (step == 0 && sign < 0.0f) continue;
      const glm::quat candidate = glm::angleAxis(sign * kPi * static_cast<float>(step) / kTurnSteps, axis);
      const bool inside = std::all_of(directions.begin(), directions.end(), [&](glm::vec3 d) {
        const float angle = polar(candidate * d, inner);
        return angle <= inner.max_angle && angle >= inner.min_angle;
      });
      if (inside) {
        turn = candidate;
        return true;
      }
    }
  }
  return false;
}

std::vector<glm::vec3> mapped_directions(const GridMapping& mapping, std::span<const glm::vec3> samples,
                                         const ReachLimits& reach) {
  std::vector<glm::vec3> directions;
  for (const glm::vec3& p : samples) directions.push_back(safe_normalize(map_point(mapping, p) - reach.root, reach.axis));
  return directions;
}

glm::vec2 grid_middle(const SourceGrid& grid) { return {0.5f * (grid.u0 + grid.u1), 0.5f * (grid.v0 + grid.v1)}; }

// A sphere about the chain root: turn, shrink if need be, then the radius (and heights).
FitTransform fit_root_sphere(const GridMapping& mapping, std::span<const glm::vec3> samples, const ReachLimits& inner) {
  FitTransform transform;
  const glm::vec2 middle = grid_middle(mapping.target_grid());
  transform.chart_from = transform.chart_to = middle;
  if (limits_directions(inner)) {
    glm::quat turn(1.0f, 0.0f, 0.0f, 0.0f);
    if (find_turn(mapped_directions(mapping, samples, inner), inner, turn)) {
      transform.turn = turn;
    } else {
      // Smaller about the patch's middle until some turn fits (as large as bisection finds); no
      // turn at all where none ever does.
      float fits = 0.0f, fails = 1.0f;
      glm::quat fitting_turn(1.0f, 0.0f, 0.0f, 0.0f);
      for (int b = 0; b < kBisections; ++b) {
        FitTransform candidate = transform;
        candidate.chart_scale = 0.5f * (fits + fails);
        if (candidate.chart_scale <= 0.0f) break;
        if (find_turn(mapped_directions(apply_fit(mapping, candidate, 1.0f), samples, inner), inner, turn)) {
          fits = candidate.chart_scale;
          fitting_turn = turn;
        } else {
          fails = candidate.chart_scale;
        }
      }
      transform.chart_scale = std::max(fits, 1.0f / 1024.0f);
      transform.turn = fitting_turn;
    }
  }
  // The radius: every distance scales with it.
  const GridMapping turned = apply_fit(mapping, transform, 1.0f);
  float nearest = INFINITY, farthest = 0.0f;
  for (const glm::vec3& p : samples) {
    const float distance = glm::length(map_point(turned, p) - inner.root);
    nearest = std::min(nearest, distance);
    farthest = std::max(farthest, distance);
  }
  const float low = inner.min_reach / std::max(nearest, 1e-30f), high = inner.max_reach / std::max(farthest, 1e-30f);
  if (low <= high) {
    transform.radius_factor = std::clamp(1.0f, low, high);
    return transform;
  }
  // Wider than the shell: the radius at the shell's middle, the heights flattened to fit.
  const float radius = turned.target().radius;
  const float middle_radius = 0.5f * (inner.min_reach + inner.max_reach);
  transform.radius_factor = middle_radius / radius;
  float flatten = 1.0f;
  for (const glm::vec3& p : samples) {
    const float height = (glm::length(map_point(turned, p) - inner.root) - radius) * transform.radius_factor;
    if (height > 0.0f) flatten = std::min(flatten, (inner.max_reach - middle_radius) / height);
    if (height < 0.0f) flatten = std::min(flatten, (middle_radius - inner.min_reach) / -height);
  }
  transform.height_factor = std::max(flatten, 0.0f);
  return transform;
}

// Any other surface: a similarity of its chart.
FitTransform fit_chart(const GridMapping& mapping, std::span<const glm::vec3> samples, const ReachLimits& inner) {
  const MotionSurface& target = mapping.target();
  glm::vec2 low(INFINITY), high(-INFINITY);
  for (const glm::vec3& p : samples) {
    const glm::vec2 uv = target.chart(map_point(mapping, p));
    low = glm::min(low, uv);
    high = glm::max(high, uv);
  }
  const glm::vec2 c0 = 0.5f * (low + high);
  // The best spot: the middle of the reachable area in the direction of the curve's middle.
  glm::vec3 toward = safe_normalize(target.point(c0) - inner.root, inner.axis);
  if (limits_directions(inner)) {
    const float angle = std::clamp(polar(toward, inner), inner.min_angle, inner.max_angle);
    const glm::vec3 side = safe_normalize(toward - inner.axis * glm::dot(inner.axis, toward), any_perpendicular(inner.axis));
    toward = inner.axis * std::cos(angle) + side * std::sin(angle);
  }
  const glm::vec2 best = target.chart(inner.root + toward * (0.5f * (inner.min_reach + inner.max_reach)));
  const glm::vec2 foot = target.chart(inner.root);

  FitTransform transform;
  transform.chart_from = c0;
  const auto outside = [&](const FitTransform& candidate) {
    return count_outside(apply_fit(mapping, candidate, 1.0f), samples, inner);
  };
  for (int step = 0; step <= kShiftSteps; ++step) {
    FitTransform candidate = transform;
    candidate.chart_to = c0 + (best - c0) * (static_cast<float>(step) / kShiftSteps);
    if (outside(candidate) == 0) return candidate;
  }
  // No shift alone fits: the largest size that does at one of the spots; if none does at any
  // size, the spot that leaves the fewest points out at half size (the clamp takes the rest).
  FitTransform chosen = transform, fallback = transform;
  bool found = false;
  int fewest = static_cast<int>(samples.size()) + 1;
  for (const glm::vec2 spot : {best, foot, 0.5f * (best + foot)}) {
    FitTransform candidate = transform;
    candidate.chart_to = spot;
    float fits = 0.0f, fails = 1.0f;
    for (int b = 0; b < kBisections; ++b) {
      candidate.chart_scale = 0.5f * (fits + fails);
      (outside(candidate) == 0 ? fits : fails) = candidate.chart_scale;
    }
    if (fits > 0.0f && (!found || fits > chosen.chart_scale)) {
      chosen = candidate;
      chosen.chart_scale = fits;
      found = true;
    }
    candidate.chart_scale = 0.5f;
    if (const int left = outside(candidate); !found && left < fewest) {
      fewest = left;
      fallback = candidate;
    }
  }
  return found ? chosen : fallback;
}

}  // namespace

std::vector<glm::vec3> fit_samples(const VectorCurve& curve) {
  std::vector<glm::vec3> samples;
  const auto& v = curve.vertices;
  const std::size_t segments = curve.closed ? v.size() : v.size() - (v.empty() ? 0 : 1);
  for (std::size_t i = 0; i < v.size(); ++i) {
    samples.push_back(v[i].position);
    if (i >= segments) continue;
    const glm::vec3 a = v[i].position, b = v[(i + 1) % v.size()].position;
    for (int s = 1; s <= kFitSamplesPerSegment; ++s)
      samples.push_back(a + (b - a) * (static_cast<float>(s) / (kFitSamplesPerSegment + 1)));
  }
  return samples;
}

GridMapping apply_fit(const GridMapping& mapping, const FitTransform& transform, float factor) {
  MotionSurface target = mapping.target();
  SourceGrid grid = mapping.target_grid();
  float height_scale = mapping.height_scale() * transform.chart_scale * transform.height_factor;
  if (target.kind == SurfaceKind::Sphere) {
    target.u_axis = glm::normalize(transform.turn * target.u_axis);
    target.v_axis = glm::normalize(transform.turn * target.v_axis);
  }
  const glm::vec2 from = transform.chart_from * factor, to = transform.chart_to * factor;
  const float s = transform.chart_scale;
  grid.u0 = to.x + s * (grid.u0 - from.x);
  grid.u1 = to.x + s * (grid.u1 - from.x);
  grid.v0 = to.y + s * (grid.v0 - from.y);
  grid.v1 = to.y + s * (grid.v1 - from.y);
  if (target.kind == SurfaceKind::Sphere && transform.radius_factor != 1.0f) {
    const float k = transform.radius_factor;
    target.radius *= k;
    grid.u0 *= k;
    grid.u1 *= k;
    grid.v0 *= k;
    grid.v1 *= k;
    height_scale *= k;
  }
  return GridMapping(mapping.source(), mapping.source_grid(), target, grid, height_scale);
}

GridMapping fit_to_reach(const GridMapping& mapping, std::span<const glm::vec3> samples, const ReachLimits& reach,
                         float margin, FitTransform& transform, FitReport& report) {
  transform = FitTransform{};
  report = FitReport{};
  report.samples = static_cast<int>(samples.size());
  report.outside_before = count_outside(mapping, samples, reach);
  const ReachLimits inner = shrunk_reach(reach, margin);
  if (count_outside(mapping, samples, inner) == 0) return mapping;
  transform = about_root(mapping.target(), reach) ? fit_root_sphere(mapping, samples, inner)
                                                  : fit_chart(mapping, samples, inner);
  const GridMapping fitted = apply_fit(mapping, transform, 1.0f);
  report.changed = true;
  report.scale = transform.chart_scale * (about_root(mapping.target(), reach) ? transform.radius_factor : 1.0f);
  report.moved = glm::length(centroid(fitted, samples) - centroid(mapping, samples));
  report.outside_after = count_outside(fitted, samples, reach);
  return fitted;
}

}  // namespace crowd::retarget
