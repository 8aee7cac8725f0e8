// One character's track as a BvhMotion: the kind's hierarchy with the character's offsets, an End
// Site after every leaf, and a row of channel values per frame.
#include <stdexcept>

#include <glm/geometric.hpp>

#include "assets/animation_export.h"

namespace crowd::assets {
namespace {

const std::vector<BvhChannel> kRootChannels = {BvhChannel::Xposition, BvhChannel::Yposition, BvhChannel::Zposition,
                                               BvhChannel::Zrotation, BvhChannel::Xrotation, BvhChannel::Yrotation};
const std::vector<BvhChannel> kJointChannels = {BvhChannel::Zrotation, BvhChannel::Xrotation, BvhChannel::Yrotation};

// The End Site closing leaf joint `j`: along its bone, the bone's radius long (straight up for a
// root standing alone or a zero-length bone, which has no direction).
glm::vec3 end_site_offset(const retarget::Joint& joint, glm::vec3 offset, float scale) {
  const float length = glm::length(offset);
  const glm::vec3 direction = length > 0.0f ? offset / length : glm::vec3(0.0f, 1.0f, 0.0f);
  return direction * (joint.radius * scale);
}

void append_rotation(std::vector<float>& values, const glm::quat& rotation) {
  const EulerZxy angles = euler_zxy_degrees(glm::dquat(rotation));
  values.push_back(static_cast<float>(angles.z));
  values.push_back(static_cast<float>(angles.x));
  values.push_back(static_cast<float>(angles.y));
}

}  // namespace

BvhMotion character_bvh(const retarget::Skeleton& skeleton, const CharacterTrack& track, const CrowdClip& clip) {
  const std::size_t n = skeleton.joints.size();
  const std::size_t frames = clip.frames.size();
  if (track.rest_offsets.size() != n || track.bone_scales.size() != n || track.root_positions.size() != frames ||
      track.local_rotations.size() != frames * n)
    throw std::invalid_argument("character_bvh: the track does not fit the skeleton and the clip");
  for (std::size_t f = 1; f < frames; ++f)
    if (clip.frames[f] != clip.frames[f - 1] + 1)
      throw std::invalid_argument("character_bvh: BVH frames are evenly spaced; the clip's frames are not consecutive");

  std::vector<bool> leaf(n, true);
  for (const retarget::Joint& joint : skeleton.joints)
    if (joint.parent >= 0) leaf[static_cast<std::size_t>(joint.parent)] = false;

  // BVH lists joints depth first; the skeleton only promises parents before children, so the
  // file's order is worked out and every joint remembered by its place in it.
  std::vector<std::vector<std::size_t>> children(n);
  for (std::size_t j = 1; j < n; ++j) children[static_cast<std::size_t>(skeleton.joints[j].parent)].push_back(j);
  std::vector<std::size_t> order;  // skeleton joints in file order (End Sites left out)
  std::vector<int> file_index(n, -1);
  BvhMotion motion;
  std::vector<std::size_t> stack = {0};
  while (!stack.empty()) {
    const std::size_t j = stack.back();
    stack.pop_back();
    const retarget::Joint& joint = skeleton.joints[j];
    file_index[j] = static_cast<int>(motion.joints.size());
    order.push_back(j);
    BvhJoint out;
    out.name = joint.name;
    out.parent = joint.parent < 0 ? -1 : file_index[static_cast<std::size_t>(joint.parent)];
    out.offset = track.rest_offsets[j];
    out.channels = j == 0 ? kRootChannels : kJointChannels;
    motion.joints.push_back(std::move(out));
    if (leaf[j]) {
      BvhJoint end;
      end.name = joint.name + "_end";
      end.parent = file_index[j];
      end.offset = end_site_offset(joint, track.rest_offsets[j], track.bone_scales[j]);
      end.end_site = true;
      motion.joints.push_back(std::move(end));
    }
    for (auto child = children[j].rbegin(); child != children[j].rend(); ++child) stack.push_back(*child);
  }

  motion.frame_time = 1.0f / clip.fps;
  motion.frame_count = static_cast<int>(frames);
  motion.values.reserve(frames * (3 + 3 * n));
  for (std::size_t f = 0; f < frames; ++f) {
    const glm::vec3 root = track.root_positions[f] - track.rest_offsets[0];
    motion.values.insert(motion.values.end(), {root.x, root.y, root.z});
    for (const std::size_t j : order) append_rotation(motion.values, track.local_rotations[f * n + j]);
  }
  return motion;
}

}  // namespace crowd::assets
