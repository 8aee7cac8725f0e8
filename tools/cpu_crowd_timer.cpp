#include "tools/cpu_crowd_timer.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <thread>

namespace crowd::tools {

CpuCrowdTimer::CpuCrowdTimer(const retarget::CrowdMotion& motion, std::span<const retarget::Character> characters)
    : motion_(motion), characters_(characters), retargets_(characters.size()), rest_offsets_(characters.size()) {
  // What does not change between frames is set up here, outside the timed step.
  for (std::size_t c = 0; c < characters.size(); ++c) {
    for (std::size_t d = 0; d < motion.drives(characters[c].kind).size(); ++d)
      retargets_[c].push_back(motion.make_drive(characters[c], d));
    const auto& skeleton = motion.scene().characters.kinds[static_cast<std::size_t>(characters[c].kind)].skeleton;
    rest_offsets_[c] = skeleton.rest_offsets(retarget::character_proportions(motion.scene().characters, characters[c]));
  }
}

double CpuCrowdTimer::time_frame(float seconds, unsigned threads) const {
  constexpr std::size_t kChunk = 256;  // characters a worker takes at a time
  std::atomic<std::size_t> next{0};
  const auto work = [&] {
    std::vector<glm::vec3> joints;
    std::vector<retarget::DrivePose> drives;
    retarget::PoseScratch scratch;
    for (;;) {
      const std::size_t begin = next.fetch_add(kChunk);
      if (begin >= characters_.size()) return;
      const std::size_t end = std::min(characters_.size(), begin + kChunk);
      for (std::size_t c = begin; c < end; ++c) {
        const auto& character = characters_[c];
        joints.resize(motion_.scene().characters.kinds[static_cast<std::size_t>(character.kind)].skeleton.joints.size());
        drives.resize(retargets_[c].size());
        retarget::pose_character(motion_, character, retargets_[c], rest_offsets_[c], seconds, joints, drives, scratch);
      }
    }
  };
  const auto start = std::chrono::steady_clock::now();
  std::vector<std::thread> pool;
  for (unsigned t = 1; t < std::max(1u, threads); ++t) pool.emplace_back(work);
  work();
  for (auto& thread : pool) thread.join();
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

}  // namespace crowd::tools
