#include "retarget/scene/distribution.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace crowd::retarget {

float Distribution::sample(float u1, float u2) const {
  if (kind == DistributionKind::Uniform) return std::min(max, min + u1 * (max - min));
  // Box–Muller on (1 − u1) ∈ (0, 1], so the logarithm is finite.
  const double radius = std::sqrt(-2.0 * std::log(1.0 - static_cast<double>(u1)));
  const double gaussian = radius * std::cos(2.0 * std::numbers::pi * static_cast<double>(u2));
  return std::clamp(static_cast<float>(mean + stddev * gaussian), min, max);
}

}  // namespace crowd::retarget
