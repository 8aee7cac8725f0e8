// The reach of a limited chain, estimated against its solver (limited_reach.h says how). The
// constants trade the estimate's resolution against its cost, which a crowd pays once per kind
// and chain: about 2,300 solves, 30–60 ms for a 16-link tentacle on one core.
#include "retarget/method/limited_reach.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include <glm/geometric.hpp>

#include "retarget/ik/direction_math.h"
#include "retarget/ik/ik_ccd.h"
#include "retarget/ik/ik_fabrik.h"
#include "retarget/ik/ik_two_bone.h"

namespace crowd::retarget {
namespace {

constexpr float kPi = 3.14159265358979f;
constexpr int kRings = 9;                          // 20° apart, the last one the antipode
constexpr float kRingStep = kPi / static_cast<float>(kRings);
constexpr int kAzimuths = 4;
constexpr int kDistanceSamples = 12;
constexpr int kBisections = 4;                     // an end found to 1/192 of the chain's length
constexpr float kMargin = 0.03f;                   // of the thickness, and of the band's width
constexpr int kCheckPoints = 64;
constexpr int kChecks = 6;
constexpr float kShrink = 0.1f;

struct Interval {
  float low = std::numeric_limits<float>::infinity();
  float high = -std::numeric_limits<float>::infinity();
  bool empty() const { return !(high >= low); }
};

class Prober {
 public:
  Prober(const ChainRig& rig, ChainSolverKind solver, const IkOptions& ik)
      : chain_(rig.view()), solver_(solver), ik_(ik) {
    for (const glm::vec3& p : rig.rest_positions) rest_.push_back(p - rig.rest_positions.front());
    positions_.resize(rest_.size());
  }

  // Whether the solver, from rest, ends within its tolerance of `target` (chain-root frame).
  bool reaches(glm::vec3 target) {
    positions_ = rest_;
    const IkResult result = solver_ == ChainSolverKind::Ccd ? solve_ccd(chain_, target, ik_, positions_)
                                                            : solve_fabrik(chain_, target, ik_, positions_);
    return result.error <= ik_.tolerance;
  }

  // The longest run of reached distances along unit `direction`, its ends refined.
  Interval along(glm::vec3 direction, float length) {
    std::vector<char> reached(kDistanceSamples + 1, 0);
    for (int m = 1; m <= kDistanceSamples; ++m)
      reached[m] = reaches(direction * (length * static_cast<float>(m) / kDistanceSamples));
    int best_first = -1, best_last = -2;
    for (int m = 1; m <= kDistanceSamples; ++m) {
      if (!reached[m]) continue;
      int last = m;
      while (last + 1 <= kDistanceSamples && reached[last + 1]) ++last;
      if (last - m > best_last - best_first) {
        best_first = m;
        best_last = last;
      }
      m = last;
    }
    Interval interval;
    if (best_first < 0) return interval;
    const float step = length / kDistanceSamples;
    // Bisect each end between the last sample reached and the first one not (or the root, or
    // the chain's full length).
    float in = step * static_cast<float>(best_first), out = in - step;
    for (int b = 0; b < kBisections; ++b) {
      const float middle = 0.5f * (in + out);
      (reaches(direction * middle) ? in : out) = middle;
    }
    interval.low = in;
    in = step * static_cast<float>(best_last);
    out = best_last == kDistanceSamples ? in : in + step;
    for (int b = 0; b < kBisections && out > in; ++b) {
      const float middle = 0.5f * (in + out);
      (reaches(direction * middle) ? in : out) = middle;
    }
    interval.high = in;
    return interval;
  }

 private:
  IkChain chain_;
  ChainSolverKind solver_;
  IkOptions ik_;
  std::vector<glm::vec3> rest_;
  std::vector<glm::vec3> positions_;
};

// A direction `polar` rad from `axis`, at `azimuth` about it.
glm::vec3 around(glm::vec3 axis, glm::vec3 first, glm::vec3 second, float polar, float azimuth) {
  return axis * std::cos(polar) + (first * std::cos(azimuth) + second * std::sin(azimuth)) * std::sin(polar);
}

ReachLimits estimate(const ChainRig& rig, ChainSolverKind solver, const IkOptions& ik) {
  const float length = chain_reach(rig.lengths).max_reach;
  const glm::vec3 rest_effector = rig.rest_positions.back() - rig.rest_positions.front();
  const glm::vec3 axis = safe_normalize(rest_effector, glm::vec3(0.0f, 1.0f, 0.0f));
  const glm::vec3 first = any_perpendicular(axis);
  const glm::vec3 second = glm::cross(axis, first);
  Prober prober(rig, solver, ik);

  // Step 1 and 2: each ring's interval.
  std::vector<Interval> rings(kRings + 1);
  for (int j = 0; j <= kRings; ++j) {
    const int azimuths = j == 0 || j == kRings ? 1 : kAzimuths;
    Interval ring{0.0f, length};
    for (int k = 0; k < azimuths; ++k) {
      const float azimuth = 2.0f * kPi * static_cast<float>(k) / kAzimuths;
      const Interval direction = prober.along(around(axis, first, second, kRingStep * static_cast<float>(j), azimuth), length);
      ring.low = std::max(ring.low, direction.low);
      ring.high = std::min(ring.high, direction.high);
    }
    rings[j] = ring;
  }
  // The band of rings j0 … j1 with the largest volume, (cos ψ_low − cos ψ_high)(max³ − min³). A
  // band need not hold the axis: a tentacle reaches badly straight along its rest line, where it
  // would have to curl up to shorten.
  ReachLimits best;
  best.axis = axis;
  double best_volume = -1.0;
  for (int j0 = 0; j0 <= kRings; ++j0) {
    Interval band{0.0f, length};
    for (int j1 = j0; j1 <= kRings; ++j1) {
      band.low = std::max(band.low, rings[j1].low);
      band.high = std::min(band.high, rings[j1].high);
      if (band.empty()) break;
      if (j1 == j0 && j0 > 0) continue;  // one ring alone has no width; ring 0 gets half a step below
      const float low_angle = kRingStep * static_cast<float>(j0);
      const float high_angle = j1 == kRings ? kAllDirections : kRingStep * std::max(static_cast<float>(j1), 0.5f);
      const double volume = (std::cos(static_cast<double>(low_angle)) - std::cos(static_cast<double>(high_angle))) *
                            (std::pow(static_cast<double>(band.high), 3.0) - std::pow(static_cast<double>(band.low), 3.0));
      if (volume > best_volume) {
        best_volume = volume;
        best.min_reach = band.low;
        best.max_reach = band.high;
        best.min_angle = low_angle;
        best.max_angle = high_angle;
      }
    }
  }
  if (best_volume < 0.0) {
    // Not even one direction is reached anywhere: the rest effector's own spot is all that is known.
    best.min_reach = best.max_reach = glm::length(rest_effector);
    best.max_angle = 0.5f * kRingStep;
    return best;
  }

  // Step 3: margins, then the check. Each point the solver misses moves the band's edge nearest
  // to it (in the band's own coordinates: the angle's cosine and the distance, each 0 at one edge
  // and 1 at the other) past it, so that a patch the solver handles badly (near a tentacle's rest
  // line) is cut out wherever it sits, a cone becoming a band about the axis if need be.
  best = shrunk_reach(best, kMargin);
  for (int check = 0; check < kChecks; ++check) {
    const float cos_low = std::cos(best.min_angle), cos_high = std::cos(best.max_angle);
    // The band's edges in its own coordinates, moved in by the misses.
    float angle_in = 0.0f, angle_out = 1.0f, distance_in = 0.0f, distance_out = 1.0f;
    bool missed = false;
    for (int i = 0; i < kCheckPoints; ++i) {
      const float u = (static_cast<float>(i) + 0.5f) / kCheckPoints;
      const float v = std::fmod(static_cast<float>(i) * 0.618034f, 1.0f);
      const float w = std::fmod(static_cast<float>(i) * 0.754878f, 1.0f);
      const float cosine = cos_low - v * (cos_low - cos_high);
      const float polar = std::acos(std::clamp(cosine, -1.0f, 1.0f));
      const glm::vec3 direction = around(axis, first, second, polar, 2.0f * kPi * w);
      if (prober.reaches(direction * (best.min_reach + u * (best.max_reach - best.min_reach)))) continue;
      missed = true;
      const float past = kShrink * 0.5f;  // how far past the miss the edge goes
      const float nearest = std::min({v, 1.0f - v, u, 1.0f - u});
      if (nearest == v) angle_in = std::max(angle_in, v + past);
      else if (nearest == 1.0f - v) angle_out = std::min(angle_out, v - past);
      else if (nearest == u) distance_in = std::max(distance_in, u + past);
      else distance_out = std::min(distance_out, u - past);
    }
    if (!missed) break;
    if (!(angle_out > angle_in) || !(distance_out > distance_in)) {
      // Misses everywhere: keep the middle tenth and let the statistics tell.
      angle_in = distance_in = 0.45f;
      angle_out = distance_out = 0.55f;
    }
    const float near_reach = best.min_reach, far_reach = best.max_reach;
    best.min_reach = near_reach + distance_in * (far_reach - near_reach);
    best.max_reach = near_reach + distance_out * (far_reach - near_reach);
    best.min_angle = std::acos(std::clamp(cos_low - angle_in * (cos_low - cos_high), -1.0f, 1.0f));
    best.max_angle = angle_out >= 1.0f && best.max_angle >= kAllDirections
                         ? kAllDirections
                         : std::acos(std::clamp(cos_low - angle_out * (cos_low - cos_high), -1.0f, 1.0f));
  }
  return best;
}

}  // namespace

ReachLimits solver_reach(const ChainRig& rig, ChainSolverKind solver, glm::vec3 pole, const IkOptions& ik) {
  if (solver == ChainSolverKind::TwoBone) return two_bone_reach(rig.view(), pole);
  if (!ik_detail::has_limits(rig.view())) return chain_reach(rig.lengths);
  return estimate(rig, solver, ik);
}

}  // namespace crowd::retarget
