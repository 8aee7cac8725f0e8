// `crowd render --dump-poses FILE`: every character's joint world positions (read back from the
// GPU), its joints' local rotations (from the CPU reference, retarget/method/crowd_motion.h: the GPU
// keeps rotations only for kinds drawn as skinned meshes) and its effector targets, per frame,
// for use in other tools (format: docs/pose_dump.md). FILE ending in .csv gets CSV; anything else
// gets JSON lines. The file is written under a temporary name and renamed into place by
// commit(), so a failed run leaves nothing behind.
#pragma once
#include <filesystem>
#include <fstream>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include <glm/vec3.hpp>

#include "assets/animation_export.h"
#include "retarget/scene/crowd.h"
#include "retarget/method/crowd_motion.h"
#include "retarget/scene/scene.h"
#include "shaders/shared/gpu_types.h"

namespace crowd::tools {

class PoseDump {
 public:
  // Opens the temporary file; throws engine::OutputError naming FILE when it cannot.
  // `first_character`: the crowd index of the first character written (a character shard's
  // first), so that the dump numbers characters as the whole crowd does.
  PoseDump(std::filesystem::path path, const retarget::Scene& scene, std::size_t first_character = 0);
  ~PoseDump();  // without commit(): removes the temporary file
  PoseDump(const PoseDump&) = delete;
  PoseDump& operator=(const PoseDump&) = delete;

  // One frame: joints as read back (data().characters[c].first_joint indexing), drive results
  // likewise (first_drive). `characters` must be the same crowd every frame and outlive this.
  void write_frame(int frame, std::span<const retarget::Character> characters,
                   std::span<const gpu::CharacterGpu> layout, std::span<const glm::vec3> joints,
                   std::span<const gpu::DriveResultGpu> drives);
  void commit();
  const std::filesystem::path& path() const { return path_; }

 private:
  std::filesystem::path path_;
  std::filesystem::path temporary_;
  const retarget::Scene& scene_;
  std::unique_ptr<retarget::CrowdMotion> motion_;
  std::vector<assets::CharacterPoser> posers_;  // per character, made at the first frame
  std::size_t first_character_ = 0;
  bool csv_ = false;
  bool committed_ = false;
  std::ofstream out_;
};

}  // namespace crowd::tools
