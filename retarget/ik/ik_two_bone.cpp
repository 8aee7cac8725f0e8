// Analytic two-bone IK with the mid joint's hinge (ik_two_bone.h states the construction). All in
// float, operation for operation as shaders/include/ik.glsl does it, so the GPU crowd matches.
#include "retarget/ik/ik_two_bone.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include <glm/geometric.hpp>

#include "retarget/ik/direction_math.h"

namespace crowd::retarget {
namespace {

constexpr float kPi = 3.14159265358979f;
// A pole whose part perpendicular to r0 is shorter than this fraction of it lies along r0: its
// side is noise.
constexpr float kOnLineFraction = 1e-6f;
// Angles within this (rad) of the hinge's range count as inside it: the rounding of acos and
// atan2 near a range end.
constexpr float kRangeSlack = 1e-6f;

struct Hinge {
  glm::vec3 reference{1.0f, 0.0f, 0.0f};  // f(0)
  glm::vec3 side{0.0f, 1.0f, 0.0f};       // f(π/2) = axis × reference
  float min_angle = 0.0f;
  float max_angle = kPi;
};

// The hinge in the root frame's coordinates: the mid joint's own, or the virtual one from the pole.
Hinge hinge_of(const IkChain& chain, glm::vec3 local_pole) {
  const glm::vec3 r0 = chain.rest_directions[0];
  // The pole may have any length, but past ~1e19 its squared length overflows and its side would
  // read as noise (inf is not more than a fraction of inf): only its direction counts, so such a
  // pole is made unit first.
  if (std::isinf(glm::dot(local_pole, local_pole))) local_pole = safe_normalize(local_pole, glm::vec3(0.0f));
  Hinge hinge;
  glm::vec3 axis;
  if (!chain.limits.empty() && chain.limits[1].kind == LimitKind::Hinge) {
    const JointLimit& limit = chain.limits[1];
    axis = safe_normalize(limit.axis, glm::vec3(0.0f, 1.0f, 0.0f));
    const glm::vec3 r1 = chain.rest_directions[1];
    hinge.reference = safe_normalize(r1 - axis * glm::dot(axis, r1), any_perpendicular(axis));
    hinge.min_angle = limit.min_angle;
    hinge.max_angle = limit.max_angle;
  } else {
    const glm::vec3 part = local_pole - r0 * glm::dot(r0, local_pole);
    const float length = glm::length(part);
    const glm::vec3 toward_pole = length > kOnLineFraction * glm::length(local_pole) && length > kMinDirectionLength
                                      ? part / length
                                      : any_perpendicular(r0);
    axis = glm::normalize(glm::cross(toward_pole, r0));
    hinge.reference = r0;
  }
  hinge.side = glm::cross(axis, hinge.reference);
  return hinge;
}

// θ moved by a whole turn into the hinge's range (within the slack), or nothing.
bool into_range(const Hinge& hinge, float& angle) {
  for (const float candidate : {angle, angle - 2.0f * kPi, angle + 2.0f * kPi}) {
    if (candidate >= hinge.min_angle - kRangeSlack && candidate <= hinge.max_angle + kRangeSlack) {
      angle = std::clamp(candidate, hinge.min_angle, hinge.max_angle);
      return true;
    }
  }
  return false;
}

// d(θ)² = base + k cos(θ − φ), evaluated as (l1 + m c)² + (l2 − m c)(l2 + m c) with m = l2 ρ and
// c = cos(θ − φ): the same number without the cancellation of l1² + l2² − 2 l1 l2 near a fold,
// where base − k would lose the small least reach of two nearly equal bones.
struct DistanceLaw {
  float l1 = 0.0f;
  float l2 = 0.0f;
  float m = 0.0f;     // l2 ρ
  float base = 0.0f;  // l1² + l2²
  float k = 0.0f;     // 2 l1 l2 ρ
  float phi = 0.0f;
  float at(float angle) const {
    const float mc = m * std::cos(angle - phi);
    return std::sqrt(std::max((l1 + mc) * (l1 + mc) + (l2 - mc) * (l2 + mc), 0.0f));
  }
};

DistanceLaw distance_law(const IkChain& chain, const Hinge& hinge) {
  const glm::vec3 r0 = chain.rest_directions[0];
  const float l1 = std::max(chain.lengths[0], 0.0f);
  const float l2 = std::max(chain.lengths[1], 0.0f);
  const float a = glm::dot(r0, hinge.reference);
  const float b = glm::dot(r0, hinge.side);
  DistanceLaw law;
  law.l1 = l1;
  law.l2 = l2;
  law.m = l2 * std::sqrt(a * a + b * b);
  law.base = l1 * l1 + l2 * l2;
  law.k = 2.0f * l1 * law.m;
  law.phi = std::atan2(b, a);
  return law;
}

// [d_lo, d_hi] over the hinge's range, and the angles inside it where d(θ) peaks (φ) and dips
// (φ + π), when they are: a distance clamped to an end takes that angle exactly, because near an
// extreme θ moves with the square root of d and would turn rounding into a visible bend.
struct DistanceRange {
  float low = 0.0f;
  float high = 0.0f;
  bool has_straightest = false;
  bool has_foldest = false;
  float straightest = 0.0f;
  float foldest = 0.0f;
};

DistanceRange distance_range(const Hinge& hinge, const DistanceLaw& law) {
  DistanceRange range;
  range.straightest = law.phi;
  range.foldest = law.phi + kPi;
  range.has_straightest = into_range(hinge, range.straightest);
  range.has_foldest = into_range(hinge, range.foldest);
  range.high = range.has_straightest ? law.at(range.straightest)
                                     : std::max(law.at(hinge.min_angle), law.at(hinge.max_angle));
  range.low = range.has_foldest ? law.at(range.foldest) : std::min(law.at(hinge.min_angle), law.at(hinge.max_angle));
  range.high = std::max(range.low, range.high);
  return range;
}

// Step 2: the hinge angle for the distance d, in [range.low, range.high].
float solve_angle(const Hinge& hinge, const DistanceLaw& law, const DistanceRange& range, float d) {
  if (!(law.k > 1e-30f)) return std::clamp(0.0f, hinge.min_angle, hinge.max_angle);  // d(θ) is constant
  if (d >= range.high && range.has_straightest) return range.straightest;
  if (d <= range.low && range.has_foldest) return range.foldest;
  // The side of φ with the larger part of the range, measured from φ's turn nearest the range.
  const float middle = 0.5f * (hinge.min_angle + hinge.max_angle);
  float phi = law.phi;
  if (phi - middle > kPi) phi -= 2.0f * kPi;
  if (middle - phi > kPi) phi += 2.0f * kPi;
  const bool plus_first = hinge.max_angle - phi >= phi - hinge.min_angle;
  // acos as atan2, the form the GPU computes precisely (shaders/include/direction_math.glsl).
  const float cosine = std::clamp((d * d - law.base) / law.k, -1.0f, 1.0f);
  const float opening = std::atan2(std::sqrt(std::max(1.0f - cosine * cosine, 0.0f)), cosine);
  float first = plus_first ? law.phi + opening : law.phi - opening;
  float second = plus_first ? law.phi - opening : law.phi + opening;
  if (into_range(hinge, first)) return first;
  if (into_range(hinge, second)) return second;
  const float to_min = std::fabs(law.at(hinge.min_angle) - d);
  const float to_max = std::fabs(law.at(hinge.max_angle) - d);
  return to_max < to_min || (to_max == to_min && plus_first) ? hinge.max_angle : hinge.min_angle;
}

// The soft-IK distance of `distance` (see the header); `soft_start` < `reach`.
float softened(float distance, float soft_start, float reach) {
  if (distance <= soft_start) return distance;
  const float span = reach - soft_start;
  return soft_start + span * (1.0f - std::exp(-(distance - soft_start) / span));
}

void check(const IkChain& chain, const char* who) {
  if (chain.bones() != 2 || chain.rest_directions.size() != 2 || !(chain.limits.empty() || chain.limits.size() == 2))
    throw std::invalid_argument(std::string(who) + ": expected a chain of 2 bones with 2 rest directions and 2 or no limits");
  if (!solves_two_bone(chain))
    throw std::invalid_argument(std::string(who) + ": the chain has a limit on its root or a cone on its mid joint");
}

}  // namespace

bool solves_two_bone(const IkChain& chain) {
  if (chain.bones() != 2) return false;
  if (chain.limits.empty()) return true;
  return chain.limits.size() == 2 && chain.limits[0].kind == LimitKind::None && chain.limits[1].kind != LimitKind::Cone;
}

ReachLimits two_bone_reach(const IkChain& chain, glm::vec3 pole, glm::vec3 root) {
  check(chain, "two_bone_reach");
  const Hinge hinge = hinge_of(chain, glm::conjugate(chain.root_frame) * pole);
  const DistanceRange range = distance_range(hinge, distance_law(chain, hinge));
  ReachLimits limits;
  limits.root = root;
  limits.min_reach = range.low;
  limits.max_reach = range.high;
  return limits;
}

IkResult solve_two_bone(const IkChain& chain, std::span<glm::vec3> positions, glm::vec3 target,
                        const TwoBoneOptions& options) {
  check(chain, "solve_two_bone");
  if (positions.size() != 3)
    throw std::invalid_argument("solve_two_bone: expected 3 positions, got " + std::to_string(positions.size()));
  const glm::quat frame = chain.root_frame;
  const glm::quat to_local = glm::conjugate(frame);
  const glm::vec3 r0 = chain.rest_directions[0];
  const float l1 = std::max(chain.lengths[0], 0.0f);
  const float l2 = std::max(chain.lengths[1], 0.0f);
  const Hinge hinge = hinge_of(chain, to_local * options.pole);
  const DistanceLaw law = distance_law(chain, hinge);
  const DistanceRange range = distance_range(hinge, law);

  // Step 1: the distance, softened, then into [d_lo, d_hi].
  const glm::vec3 root = positions[0];
  const glm::vec3 to_target = target - root;
  const float distance = ik_detail::distance_between(target, root);
  float solved = distance;
  const float soften = std::clamp(options.soften, 0.0f, 1.0f);
  const float soft_start = std::max(range.high * (1.0f - soften), range.low);
  if (soften > 0.0f && soft_start < range.high) solved = softened(distance, soft_start, range.high);
  solved = std::clamp(solved, range.low, range.high);

  // Step 2: the hinge angle and the local effector.
  const float angle = solve_angle(hinge, law, range, solved);
  const glm::vec3 forearm = hinge.reference * std::cos(angle) + hinge.side * std::sin(angle);
  const glm::vec3 effector = r0 * l1 + forearm * l2;
  const float reached = glm::length(effector);

  // Step 3: the shortest arc from r0 that turns the effector onto the target's direction (the
  // rest effector's own direction for a target on the root: no turn).
  const glm::vec3 direction = safe_normalize(to_local * to_target, safe_normalize(effector, r0));
  const glm::vec3 mirrored = effector - r0 * (2.0f * glm::dot(r0, effector));
  const glm::vec3 gap = mirrored - direction * reached;
  glm::vec3 normal;
  if (glm::length(gap) > 1e-6f * std::max(reached, kMinDirectionLength)) {
    normal = glm::normalize(gap);
  } else {
    // Every plane through the target's line reflects it onto itself: take the one nearest r0.
    normal = safe_normalize(r0 - direction * glm::dot(r0, direction), any_perpendicular(direction));
  }
  const glm::vec3 upper = -r0 + normal * (2.0f * glm::dot(normal, r0));
  const glm::vec3 reflected = forearm - r0 * (2.0f * glm::dot(r0, forearm));
  const glm::vec3 turned_forearm = reflected - normal * (2.0f * glm::dot(normal, reflected));

  positions[1] = root + frame * (upper * l1);
  const bool hinge_reachable = distance >= range.low && distance <= range.high;
  positions[2] = hinge_reachable && solved == distance ? target : positions[1] + frame * (turned_forearm * l2);

  IkResult result;
  result.error = ik_detail::distance_between(positions[2], target);
  const bool length_reachable = distance >= std::fabs(l1 - l2) && distance <= l1 + l2;
  result.status = !length_reachable                       ? IkStatus::OutOfReach
                  : !hinge_reachable || solved < distance ? IkStatus::Limited
                                                          : IkStatus::Reached;
  return result;
}

}  // namespace crowd::retarget
