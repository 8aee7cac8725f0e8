#include "retarget/method/curve.h"

#include <cmath>
#include <string>

#include "retarget/scene/input_error.h"

namespace crowd::retarget {

float StandardModel::total_length() const {
  // Summed in double so that a long chain of short bones loses no length to rounding.
  double total = 0.0;
  for (const float length : bone_lengths) total += length;
  return static_cast<float>(total);
}

void validate_curve_points(std::span<const glm::vec3> points) {
  if (points.size() < kMinCurvePoints)
    throw InputError("curve: expected at least " + std::to_string(kMinCurvePoints) + " samples, got " +
                     std::to_string(points.size()));
  for (std::size_t i = 0; i < points.size(); ++i)
    if (!std::isfinite(points[i].x) || !std::isfinite(points[i].y) || !std::isfinite(points[i].z))
      throw InputError("curve: points[" + std::to_string(i) + "]: expected finite coordinates");
}

}  // namespace crowd::retarget
