// `crowd render --dump-poses FILE`: every character's joint world positions and its effector
// targets, per frame, for use in other tools (format: docs/pose_dump.md). FILE ending in .csv
// gets CSV; anything else gets JSON lines. The file is written under a temporary name and
// renamed into place by commit(), so a failed run leaves nothing behind.
#pragma once
#include <filesystem>
#include <fstream>
#include <span>
#include <string>

#include <glm/vec3.hpp>

#include "retarget/crowd.h"
#include "retarget/scene.h"
#include "shaders/shared/gpu_types.h"

namespace crowd::tools {

class PoseDump {
 public:
  // Opens the temporary file; throws engine::OutputError naming FILE when it cannot.
  PoseDump(std::filesystem::path path, const retarget::Scene& scene);
  ~PoseDump();  // without commit(): removes the temporary file
  PoseDump(const PoseDump&) = delete;
  PoseDump& operator=(const PoseDump&) = delete;

  // One frame: joints as read back (data().characters[c].first_joint indexing), drive results
  // likewise (first_drive).
  void write_frame(int frame, std::span<const retarget::Character> characters,
                   std::span<const gpu::CharacterGpu> layout, std::span<const glm::vec3> joints,
                   std::span<const gpu::DriveResultGpu> drives);
  void commit();
  const std::filesystem::path& path() const { return path_; }

 private:
  std::filesystem::path path_;
  std::filesystem::path temporary_;
  const retarget::Scene& scene_;
  bool csv_ = false;
  bool committed_ = false;
  std::ofstream out_;
};

}  // namespace crowd::tools
