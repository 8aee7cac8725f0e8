// BVH hierarchy -> retarget::Skeleton. Both store a rest offset per joint in the parent's frame
// with identity rest rotations, so the conversion is a copy, scaled, plus the root's standing
// height and bone radii to draw with.
#include "assets/bvh_skeleton.h"

#include <algorithm>
#include <cmath>
#include <unordered_map>

#include <glm/geometric.hpp>

#include "retarget/scene/input_error.h"

namespace crowd::assets {
namespace {

// The capsules a bone is drawn with: a tenth of its length reads as a limb; the bounds keep a
// finger from vanishing and a long spine from turning into a barrel.
constexpr float kRadiusPerLength = 0.1f;
constexpr float kMinRadius = 0.01f;
constexpr float kMaxRadius = 0.06f;

}  // namespace

retarget::Skeleton bvh_skeleton(const BvhMotion& motion, float metres_per_unit, std::string name) {
  const auto fail = [&](const std::string& what) { throw retarget::InputError("BVH skeleton " + name + ": " + what); };
  if (!std::isfinite(metres_per_unit) || !(metres_per_unit > 0.0f))
    fail("expected a finite number of metres per unit > 0");
  if (motion.joints.empty()) fail("expected at least one joint");

  retarget::Skeleton skeleton;
  std::unordered_map<std::string, std::size_t> index_of;
  std::vector<float> longest(motion.joints.size(), 0.0f);
  std::vector<float> height(motion.joints.size(), 0.0f);  // rest y relative to the root
  float lowest = 0.0f;
  for (std::size_t i = 0; i < motion.joints.size(); ++i) {
    const BvhJoint& joint = motion.joints[i];
    const std::string which = "joint " + std::to_string(i) + " \"" + joint.name + "\"";
    if (joint.name.empty()) fail(which + ": expected a non-empty name");
    if (const auto [it, added] = index_of.emplace(joint.name, i); !added)
      fail(which + ": the name of joint " + std::to_string(it->second) + " again; joint names must be unique");
    if (i == 0 ? joint.parent != -1 : (joint.parent < 0 || static_cast<std::size_t>(joint.parent) >= i))
      fail(which + ": expected joint 0 as the only root and every parent before its children");
    retarget::Joint out;
    out.name = joint.name;
    out.parent = joint.parent;
    out.rest_offset = joint.offset * metres_per_unit;
    if (joint.parent >= 0) {
      const auto parent = static_cast<std::size_t>(joint.parent);
      const float length = glm::length(out.rest_offset);
      longest[i] = std::max(longest[i], length);
      longest[parent] = std::max(longest[parent], length);
      height[i] = height[parent] + out.rest_offset.y;
      lowest = std::min(lowest, height[i]);
    }
    skeleton.joints.push_back(std::move(out));
  }
  skeleton.joints.front().rest_offset.y = -lowest;
  for (std::size_t i = 0; i < skeleton.joints.size(); ++i)
    skeleton.joints[i].radius = std::clamp(kRadiusPerLength * longest[i], kMinRadius, kMaxRadius);
  skeleton.name = std::move(name);
  return skeleton;
}

}  // namespace crowd::assets
