// The CPU reference's time for one crowd frame (retarget/method/crowd_motion.h: every drive of every
// character solved and posed), on a fixed pool of threads that take chunks of characters from a
// shared counter: what `crowd bench` compares the GPU with.
#pragma once
#include <span>
#include <vector>

#include "retarget/method/character_retarget.h"
#include "retarget/scene/crowd.h"
#include "retarget/method/crowd_motion.h"

namespace crowd::tools {

class CpuCrowdTimer {
 public:
  // Builds every character's retargets once (not timed).
  CpuCrowdTimer(const retarget::CrowdMotion& motion, std::span<const retarget::Character> characters);
  // Seconds of wall time to pose every character at scene time `seconds` on `threads` threads.
  double time_frame(float seconds, unsigned threads) const;

 private:
  const retarget::CrowdMotion& motion_;
  std::span<const retarget::Character> characters_;
  std::vector<std::vector<retarget::CharacterRetarget>> retargets_;
  std::vector<std::vector<glm::vec3>> rest_offsets_;  // per character, Skeleton::rest_offsets
};

}  // namespace crowd::tools
