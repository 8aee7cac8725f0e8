// A mocap joint's track as the paper's initial motion curve (II.B.1). The curve is stored in the
// standard model's chain-root frame (retarget/method/curve.h), so the chain root's position is taken out; the
// root's heading is taken out too, because a performer who turns while waving should give the
// same wave, not a wave smeared around a circle.
#include "assets/bvh_curve.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <string_view>
#include <utility>

#include <glm/geometric.hpp>
#include <glm/gtc/quaternion.hpp>

#include "retarget/scene/input_error.h"

namespace crowd::assets {
namespace {

using retarget::InputError;

// The known names an unknown-joint message lists before "…".
constexpr std::size_t kNamesShown = 8;
// |forward projected on the ground| below this (sin 0.01°) leaves no heading to read from it.
constexpr float kVerticalForward = 1.75e-4f;

bool same_ignoring_case(std::string_view a, std::string_view b) {
  return a.size() == b.size() && std::equal(a.begin(), a.end(), b.begin(), [](char x, char y) {
           return std::tolower(static_cast<unsigned char>(x)) == std::tolower(static_cast<unsigned char>(y));
         });
}

class CurveRequest {
 public:
  CurveRequest(const BvhMotion& motion, const BvhCurveOptions& options) : motion_(motion), options_(options) {}

  [[noreturn]] void fail(const std::string& what) const { throw InputError(options_.source + ": " + what); }

  int joint(const std::string& name, const std::string& option) const {
    const int index = motion_.find(name);
    if (index >= 0) return index;
    std::string known;
    for (std::size_t i = 0; i < motion_.joints.size(); ++i) {
      if (same_ignoring_case(motion_.joints[i].name, name))
        fail(option + " \"" + name + "\": no such joint; did you mean \"" + motion_.joints[i].name + "\"?");
      if (i < kNamesShown) known += (i ? ", " : "") + motion_.joints[i].name;
    }
    if (motion_.joints.size() > kNamesShown) known += ", ...";
    fail(option + " \"" + name + "\": no such joint; the file has " + std::to_string(motion_.joints.size()) +
         " (" + known + ")");
  }

  // The joints from `ancestor` (exclusive) down to `joint` (inclusive), root first.
  std::vector<int> path(int ancestor, int joint) const {
    std::vector<int> below;
    std::string ancestors;
    for (int j = joint; j != ancestor; j = motion_.joints[static_cast<std::size_t>(j)].parent) {
      if (j < 0)
        fail("relative-to \"" + options_.relative_to + "\": not an ancestor of joint \"" + options_.joint +
             "\" (its ancestors: " + (ancestors.empty() ? std::string("none, it is the root") : ancestors) + ")");
      below.push_back(j);
      const int parent = motion_.joints[static_cast<std::size_t>(j)].parent;
      if (parent >= 0) ancestors += (ancestors.empty() ? "" : ", ") + motion_.joints[static_cast<std::size_t>(parent)].name;
    }
    if (below.empty())
      fail("relative-to \"" + options_.relative_to + "\": is the joint itself; expected one of its ancestors");
    std::reverse(below.begin(), below.end());
    return below;
  }

  std::pair<int, int> frames() const {
    const int count = motion_.frame_count;
    const int first = options_.first_frame;
    const int last = options_.last_frame < 0 ? count - 1 : options_.last_frame;
    const std::string range = "frames " + std::to_string(first) + "-" + std::to_string(last);
    if (first < 0 || first >= count || last >= count)
      fail(range + ": expected frames in 0-" + std::to_string(count - 1) + " (the file has " + std::to_string(count) +
           ")");
    if (first > last) fail(range + ": the last frame comes before the first");
    if (static_cast<std::size_t>(last - first + 1) < retarget::kMinCurvePoints)
      fail(range + ": expected at least " + std::to_string(retarget::kMinCurvePoints) + " frames, got " +
           std::to_string(last - first + 1));
    return {first, last};
  }

 private:
  const BvhMotion& motion_;
  const BvhCurveOptions& options_;
};

}  // namespace

glm::quat bvh_root_heading(const glm::quat& rotation) {
  const glm::vec3 forward = rotation * glm::vec3(0.0f, 0.0f, 1.0f);
  glm::vec2 ground(forward.x, forward.z);
  if (glm::length(ground) < kVerticalForward) {
    // Pitched forward onto its face, the body's up axis points the way it was facing; pitched
    // back, the opposite way.
    const glm::vec3 up = rotation * glm::vec3(0.0f, 1.0f, 0.0f);
    ground = (forward.y < 0.0f ? 1.0f : -1.0f) * glm::vec2(up.x, up.z);
  }
  return glm::angleAxis(std::atan2(ground.x, ground.y), glm::vec3(0.0f, 1.0f, 0.0f));
}

retarget::RawCurve bvh_joint_curve(const BvhMotion& motion, const BvhCurveOptions& options) {
  const CurveRequest request(motion, options);
  if (!std::isfinite(options.metres_per_unit) || !(options.metres_per_unit > 0.0f))
    request.fail("units: expected a finite number of metres per unit > 0");
  const int effector = request.joint(options.joint, "joint");
  const int chain_root = request.joint(options.relative_to, "relative-to");
  const std::vector<int> bones = request.path(chain_root, effector);
  const auto [first, last] = request.frames();

  retarget::RawCurve curve;
  curve.dimension = 3;
  curve.closed = false;
  const std::string stem = std::filesystem::path(options.source).stem().string();
  curve.model.skeleton = stem.empty() ? "bvh" : stem;
  curve.model.chain = options.relative_to + "-" + options.joint;
  for (const int j : bones) {
    const float length = glm::length(motion.joints[static_cast<std::size_t>(j)].offset) * options.metres_per_unit;
    if (length > 0.0f) curve.model.bone_lengths.push_back(length);
  }
  if (curve.model.bone_lengths.empty())
    request.fail("relative-to \"" + options.relative_to + "\" and joint \"" + options.joint +
                 "\": every bone between them has length 0, so the chain has no reach");

  for (int frame = first; frame <= last; ++frame) {
    const BvhPose pose = bvh_pose(motion, frame);
    glm::vec3 offset = pose.positions[static_cast<std::size_t>(effector)] - pose.positions[static_cast<std::size_t>(chain_root)];
    if (options.axes == BvhCurveAxes::RootHeading) offset = glm::inverse(bvh_root_heading(pose.rotations.front())) * offset;
    curve.points.push_back(offset * options.metres_per_unit);
    curve.times.push_back(static_cast<float>(static_cast<double>(frame - first) * motion.frame_time));
  }
  return curve;
}

}  // namespace crowd::assets
