#include "engine/viewer/picked_character.h"

#include <algorithm>

namespace crowd::engine::viewer {

void PickedCharacter::pick(std::optional<int> index, std::vector<float> ratios) {
  index_ = index;
  ratios_ = std::move(ratios);
  error_sum_ = error_max_ = 0.0;
  samples_ = clamped_ = 0;
}

void PickedCharacter::sample(std::span<const gpu::DriveResultGpu> results) {
  for (const auto& r : results) {
    error_sum_ += r.error;
    error_max_ = std::max(error_max_, static_cast<double>(r.error));
    clamped_ += r.clamped ? 1 : 0;
    ++samples_;
  }
}

}  // namespace crowd::engine::viewer
