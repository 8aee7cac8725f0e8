// A per-character random quantity of a scene (overall scale, a limb's length factor, curve phase,
// playback speed): uniform in [min, max], or normal with mean and standard deviation clamped to
// [min, max]. A constant is a uniform range with min == max.
#pragma once

namespace crowd::retarget {

enum class DistributionKind { Uniform, Normal };

struct Distribution {
  float min = 1.0f;
  float max = 1.0f;
  DistributionKind kind = DistributionKind::Uniform;
  float mean = 1.0f;    // normal only
  float stddev = 0.0f;  // normal only, >= 0

  // The value for two independent uniform draws u1, u2 in [0, 1). Uniform uses u1 alone, as
  // min + u1 · (max − min) (capped at max against rounding); normal uses both (Box–Muller), so
  // every distribution costs a character the same two draws and changing one distribution
  // leaves every other draw of the crowd as it was.
  float sample(float u1, float u2) const;
};

// A distribution that always gives `value`.
inline Distribution constant_distribution(float value) { return Distribution{value, value}; }

}  // namespace crowd::retarget
