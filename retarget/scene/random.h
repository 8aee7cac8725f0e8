// The one random number source of crowd generation. std::uniform_*_distribution is
// implementation-defined, so the same seed would give different crowds with libstdc++ and
// libc++; these conversions depend on the engine's bits alone, and std::mt19937_64's sequence is
// fixed by the standard.
#pragma once
#include <cstddef>
#include <cstdint>
#include <random>

namespace crowd::retarget {

class Random {
 public:
  explicit Random(std::uint64_t seed) : engine_(seed) {}

  // Uniform in [0, 1): the top 24 bits, exactly representable as a float.
  float unit() { return static_cast<float>(engine_() >> 40) * 0x1p-24f; }
  // Uniform in [-1, 1).
  float symmetric() { return 2.0f * unit() - 1.0f; }
  // Uniform over {0, ..., n - 1} for 0 < n < 2^32: the top 32 bits scaled by n.
  std::size_t below(std::size_t n) { return static_cast<std::size_t>(((engine_() >> 32) * n) >> 32); }

 private:
  std::mt19937_64 engine_;
};

}  // namespace crowd::retarget
