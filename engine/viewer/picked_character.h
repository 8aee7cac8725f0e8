// The character the user clicked: which one, the bone-length ratio of each of its drives, and its
// effector error and clamping sampled every few frames while it stays picked.
#pragma once
#include <optional>
#include <span>
#include <vector>

#include "shaders/shared/gpu_types.h"

namespace crowd::engine::viewer {

class PickedCharacter {
 public:
  const std::optional<int>& index() const { return index_; }
  // Picks `index` (nullopt: none) with its drives' ratios; the statistics start from zero.
  void pick(std::optional<int> index, std::vector<float> ratios = {});
  // Adds one readback of its drives' results.
  void sample(std::span<const gpu::DriveResultGpu> results);

  std::span<const float> ratios() const { return ratios_; }
  int samples() const { return samples_; }
  double mean_error() const { return samples_ ? error_sum_ / samples_ : 0.0; }
  double max_error() const { return error_max_; }
  double clamped_fraction() const { return samples_ ? static_cast<double>(clamped_) / samples_ : 0.0; }

 private:
  std::optional<int> index_;
  std::vector<float> ratios_;
  double error_sum_ = 0.0, error_max_ = 0.0;
  int samples_ = 0, clamped_ = 0;
};

}  // namespace crowd::engine::viewer
