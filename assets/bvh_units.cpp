// The size of a BVH file's unit, which the format does not record: guessed from what the
// skeleton looks like, or given by the user.
#include <algorithm>
#include <charconv>
#include <cmath>
#include <system_error>

#include "assets/bvh.h"
#include "retarget/scene/input_error.h"

namespace crowd::assets {
namespace {

// CMU's ASF skeletons declare ":units length 0.45": a unit is 1 / 0.45 inches, which puts an
// adult's hips about 17 units up.
constexpr float kCmuMetresPerUnit = 0.0254f / 0.45f;
constexpr float kCmuMinHipHeight = 10.0f;
constexpr float kCmuMaxHipHeight = 30.0f;
// A standing human's hips are about 1 m up: 10 units is far too tall for metres and plausible for
// anything from centimetres (about 100) to CMU's units.
constexpr float kCentimetreMinHipHeight = 10.0f;

bool has_cmu_names(const BvhMotion& motion) {
  return (motion.find("LHipJoint") >= 0 || motion.find("RHipJoint") >= 0) && motion.find("LowerBack") >= 0;
}

}  // namespace

float default_bvh_units(const BvhMotion& motion) {
  const BvhPose pose = bvh_pose(motion, 0);
  float lowest = pose.positions.front().y;
  for (const glm::vec3& p : pose.positions) lowest = std::min(lowest, p.y);
  const float hip_height = pose.positions.front().y - lowest;
  if (has_cmu_names(motion) && hip_height >= kCmuMinHipHeight && hip_height <= kCmuMaxHipHeight)
    return kCmuMetresPerUnit;
  return hip_height > kCentimetreMinHipHeight ? 0.01f : 1.0f;
}

float parse_bvh_units(std::string_view text, const std::string& option) {
  if (text == "cm") return 0.01f;
  if (text == "m") return 1.0f;
  if (text == "in") return 0.0254f;
  float value = 0.0f;
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (!text.empty() && error == std::errc() && end == text.data() + text.size() && std::isfinite(value) &&
      value > 0.0f)
    return value;
  throw retarget::InputError(option + " " + std::string(text) +
                             ": expected cm, m, in or metres per unit (a number > 0)");
}

}  // namespace crowd::assets
