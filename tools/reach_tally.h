// What the reach did to a crowd's targets over a render, for stats.json: per kind, the targets
// clamped, dropped and missed (the effector ended farther than the scene's tolerance from its
// target) and the effector errors; per character, its drives that were clamped, dropped or
// missed at least once, and what fitting its target to its reach did (ReachMode::Fit).
#pragma once
#include <cstdint>
#include <span>
#include <vector>

#include <nlohmann/json.hpp>

#include "engine/crowd_gpu_data.h"
#include "retarget/scene/crowd.h"
#include "retarget/scene/scene.h"
#include "shaders/shared/gpu_types.h"

namespace crowd::tools {

class ReachTally {
 public:
  // `first_character`: the crowd index of characters[0] (a character shard's first), as the
  // per-character entries name them.
  ReachTally(const retarget::Scene& scene, std::span<const retarget::Character> characters,
             const engine::CrowdGpuData& data, std::size_t first_character = 0);

  // One frame's drive results, as CrowdRenderer::read_drive_results gives them.
  void add_frame(std::span<const gpu::DriveResultGpu> drives);

  // {"kinds": [...], "characters": [...], "characters_affected": n}
  nlohmann::json to_json() const;

 private:
  struct Counts {
    std::uint64_t targets = 0, clamped = 0, dropped = 0, missed = 0;
    double error_sum = 0.0, max_error = 0.0;
  };
  const retarget::Scene& scene_;
  std::span<const retarget::Character> characters_;
  const engine::CrowdGpuData& data_;
  std::size_t first_character_;
  float tolerance_;
  std::vector<Counts> kinds_;
  std::vector<Counts> drives_;  // per drive of every character (data.characters[c].first_drive)
};

}  // namespace crowd::tools
