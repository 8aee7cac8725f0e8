// Forward kinematics of a BVH frame. The chain from the root to a CMU fingertip is ten joints
// deep and a clip is thousands of frames long; the transforms are composed in double so that the
// bone lengths FK yields stay the offsets' to float precision on every frame.
#include <glm/gtc/quaternion.hpp>

#include "assets/bvh.h"

namespace crowd::assets {
namespace {

constexpr double kRadiansPerDegree = 3.14159265358979323846 / 180.0;

}  // namespace

BvhPose bvh_pose(const BvhMotion& motion, int frame) {
  const std::span<const float> values = motion.frame(frame);
  const std::size_t count = motion.joints.size();
  std::vector<glm::dvec3> positions(count);
  std::vector<glm::dquat> rotations(count);
  std::size_t next = 0;
  for (std::size_t j = 0; j < count; ++j) {
    const BvhJoint& joint = motion.joints[j];
    glm::dvec3 translation(joint.offset);
    glm::dquat rotation(1.0, 0.0, 0.0, 0.0);
    for (const BvhChannel channel : joint.channels) {
      const double value = values[next++];
      switch (channel) {
        case BvhChannel::Xposition: translation.x += value; break;
        case BvhChannel::Yposition: translation.y += value; break;
        case BvhChannel::Zposition: translation.z += value; break;
        case BvhChannel::Xrotation: rotation = rotation * glm::angleAxis(value * kRadiansPerDegree, glm::dvec3(1, 0, 0)); break;
        case BvhChannel::Yrotation: rotation = rotation * glm::angleAxis(value * kRadiansPerDegree, glm::dvec3(0, 1, 0)); break;
        case BvhChannel::Zrotation: rotation = rotation * glm::angleAxis(value * kRadiansPerDegree, glm::dvec3(0, 0, 1)); break;
      }
    }
    if (joint.parent < 0) {
      positions[j] = translation;
      rotations[j] = rotation;
    } else {
      const auto parent = static_cast<std::size_t>(joint.parent);
      positions[j] = positions[parent] + rotations[parent] * translation;
      rotations[j] = rotations[parent] * rotation;
    }
  }
  BvhPose pose;
  pose.positions.reserve(count);
  pose.rotations.reserve(count);
  for (std::size_t j = 0; j < count; ++j) {
    pose.positions.emplace_back(positions[j]);
    pose.rotations.emplace_back(glm::normalize(rotations[j]));
  }
  return pose;
}

}  // namespace crowd::assets
