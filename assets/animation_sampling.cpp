// Sampling the CPU reference into what the exporters write: per joint the local rotation that,
// composed down the hierarchy from the root, gives back pose_character's global rotations.
#include <cstdio>
#include <stdexcept>

#include "assets/animation_export.h"

namespace crowd::assets {

std::string character_export_name(int index) {
  char name[32];
  std::snprintf(name, sizeof(name), "character_%05d", index);
  return name;
}

CharacterPoser::CharacterPoser(const retarget::CrowdMotion& motion, const retarget::Character& character)
    : motion_(&motion), character_(&character) {
  const retarget::Scene& scene = motion.scene();
  const retarget::Skeleton& skeleton = scene.characters.kinds.at(static_cast<std::size_t>(character.kind)).skeleton;
  const retarget::Proportions proportions = retarget::character_proportions(scene.characters, character);
  offsets_ = skeleton.rest_offsets(proportions);
  for (std::size_t d = 0; d < motion.drives(character.kind).size(); ++d)
    retargets_.push_back(motion.make_drive(character, d, proportions));
  const std::size_t n = skeleton.joints.size();
  joints_world_.resize(n);
  global_.resize(n);
  local_.resize(n);
  drives_.resize(retargets_.size());
}

void CharacterPoser::pose(float seconds) {
  retarget::pose_character(*motion_, *character_, retargets_, offsets_, seconds, joints_world_, global_, drives_,
                           scratch_);
  const auto& joints = motion_->scene().characters.kinds[static_cast<std::size_t>(character_->kind)].skeleton.joints;
  // The world turns the character frame by its heading, so the root's rotation seen from the
  // world is the heading's times its global one.
  const glm::quat heading = glm::angleAxis(character_->yaw, glm::vec3(0.0f, 1.0f, 0.0f));
  for (std::size_t j = 0; j < joints.size(); ++j) {
    const int parent = joints[j].parent;
    local_[j] = glm::normalize(parent < 0 ? heading * global_[j]
                                          : glm::conjugate(global_[static_cast<std::size_t>(parent)]) * global_[j]);
  }
}

CrowdClip sample_crowd_clip(const retarget::CrowdMotion& motion, std::span<const retarget::Character> crowd,
                            std::span<const int> characters, std::span<const int> frames) {
  if (frames.empty()) throw std::invalid_argument("sample_crowd_clip: no frames");
  for (std::size_t f = 1; f < frames.size(); ++f)
    if (frames[f] <= frames[f - 1]) throw std::invalid_argument("sample_crowd_clip: frames not strictly ascending");
  const retarget::Scene& scene = motion.scene();
  CrowdClip clip;
  clip.frames.assign(frames.begin(), frames.end());
  clip.fps = scene.render.fps;
  for (const int index : characters) {
    if (index < 0 || static_cast<std::size_t>(index) >= crowd.size())
      throw std::invalid_argument("sample_crowd_clip: character " + std::to_string(index) + " is not in the crowd");
    const retarget::Character& character = crowd[static_cast<std::size_t>(index)];
    CharacterPoser poser(motion, character);
    CharacterTrack track;
    track.character = index;
    track.kind = character.kind;
    track.name = character_export_name(index);
    track.bone_scales = retarget::character_proportions(scene.characters, character).bone_scale;
    track.rest_offsets.assign(poser.rest_offsets().begin(), poser.rest_offsets().end());
    track.placement = character.position;
    track.yaw = character.yaw;
    const std::size_t n = track.rest_offsets.size();
    track.root_positions.reserve(frames.size());
    track.local_rotations.reserve(frames.size() * n);
    for (const int frame : frames) {
      poser.pose(retarget::frame_seconds(scene.render, frame));
      track.root_positions.push_back(poser.joints_world()[0]);
      track.local_rotations.insert(track.local_rotations.end(), poser.local_rotations().begin(),
                                   poser.local_rotations().end());
    }
    clip.tracks.push_back(std::move(track));
  }
  return clip;
}

}  // namespace crowd::assets
