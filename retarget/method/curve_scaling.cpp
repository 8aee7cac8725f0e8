// Scaling and placement (paper II.B steps 4 and 5): the ratio definitions and the offset.
// curve_scaling.h says why the ratio is a single number and what each definition means.
#include "retarget/method/curve_scaling.h"

#include <cmath>
#include <cstddef>
#include <string>
#include <utility>

#include "retarget/method/finite.h"
#include "retarget/scene/input_error.h"

namespace crowd::retarget {
namespace {

float checked_ratio(double ratio) {
  const float result = static_cast<float>(ratio);
  if (!std::isfinite(result) || !(result > 0.0f))
    throw InputError("bone-length ratio: " + std::to_string(ratio) + " is outside the float range");
  return result;
}

// Sums in double so that a long tentacle's total does not depend on summation order at float
// precision; validates every length on the way.
double checked_total(std::span<const float> lengths, const char* which) {
  if (lengths.empty()) throw InputError(std::string("bone-length ratio: the ") + which + " chain has no bones");
  double total = 0.0;
  for (std::size_t i = 0; i < lengths.size(); ++i) {
    if (!std::isfinite(lengths[i]) || lengths[i] < 0.0f)
      throw InputError(std::string("bone-length ratio: ") + which + " bone_lengths[" + std::to_string(i) +
                       "]: expected a finite length >= 0 m, got " + std::to_string(lengths[i]));
    total += lengths[i];
  }
  if (!(total > 0.0))
    throw InputError(std::string("bone-length ratio: the ") + which + " chain has total length 0");
  return total;
}

}  // namespace

std::string to_string(RatioMethod method) { return method == RatioMethod::TotalLength ? "total" : "mean-bone"; }

RatioMethod parse_ratio_method(std::string_view name, const std::string& where) {
  if (name == "total") return RatioMethod::TotalLength;
  if (name == "mean-bone") return RatioMethod::MeanBone;
  throw InputError(where + ": expected \"total\" or \"mean-bone\", got \"" + std::string(name) + "\"");
}

float bone_length_ratio(std::span<const float> target_lengths, std::span<const float> standard_lengths,
                        RatioMethod method) {
  const double target_total = checked_total(target_lengths, "target");
  const double standard_total = checked_total(standard_lengths, "standard");
  if (method == RatioMethod::TotalLength) return checked_ratio(target_total / standard_total);

  if (target_lengths.size() != standard_lengths.size())
    throw InputError("bone-length ratio (mean-bone): the target chain has " + std::to_string(target_lengths.size()) +
                     " bones, the standard chain " + std::to_string(standard_lengths.size()) +
                     ": expected the same count (use \"total\" across topologies)");
  double sum = 0.0;
  for (std::size_t i = 0; i < standard_lengths.size(); ++i) {
    if (!(standard_lengths[i] > 0.0f))
      throw InputError("bone-length ratio (mean-bone): standard bone_lengths[" + std::to_string(i) +
                       "] is 0: a per-bone ratio needs every standard bone > 0");
    sum += static_cast<double>(target_lengths[i]) / standard_lengths[i];
  }
  return checked_ratio(sum / static_cast<double>(standard_lengths.size()));
}

Placement make_placement(const PlacementInput& input) {
  if (!std::isfinite(input.ratio) || !(input.ratio > 0.0f))
    throw InputError("placement: ratio: expected a finite number > 0, got " + std::to_string(input.ratio));
  const std::pair<const char*, glm::vec3> positions[] = {{"curve_start", input.curve_start},
                                                         {"standard_root", input.standard_root},
                                                         {"target_root", input.target_root},
                                                         {"target_effector", input.target_effector}};
  for (const auto& [name, p] : positions)
    if (!finite(p)) throw InputError(std::string("placement: ") + name + ": expected finite coordinates");
  Placement placement;
  placement.ratio = input.ratio;
  placement.standard_root = input.standard_root;
  placement.target_root = input.target_root;
  placement.curve_start = input.curve_start;
  placement.offset = input.target_effector - placement.scale(input.curve_start);
  return placement;
}

}  // namespace crowd::retarget
