#include "tools/reach_tally.h"

#include <algorithm>

namespace crowd::tools {

ReachTally::ReachTally(const retarget::Scene& scene, std::span<const retarget::Character> characters,
                       const engine::CrowdGpuData& data, std::size_t first_character)
    : scene_(scene),
      characters_(characters),
      data_(data),
      first_character_(first_character),
      tolerance_(scene.motion.tolerance),
      kinds_(scene.characters.kinds.size()),
      drives_(data.drive_count) {}

void ReachTally::add_frame(std::span<const gpu::DriveResultGpu> drives) {
  for (std::size_t c = 0; c < characters_.size(); ++c) {
    const std::uint64_t first = data_.characters[c].first_drive;
    const std::uint64_t last = c + 1 < characters_.size() ? data_.characters[c + 1].first_drive : data_.drive_count;
    Counts& kind = kinds_[static_cast<std::size_t>(characters_[c].kind)];
    for (std::uint64_t d = first; d < last; ++d) {
      const gpu::DriveResultGpu& r = drives[d];
      for (Counts* counts : {&kind, &drives_[d]}) {
        ++counts->targets;
        counts->clamped += r.clamped != 0 ? 1 : 0;
        counts->dropped += (r.flags & CROWD_DRIVE_DROPPED) != 0 ? 1 : 0;
        counts->missed += r.error > tolerance_ ? 1 : 0;
        counts->error_sum += r.error;
        counts->max_error = std::max(counts->max_error, static_cast<double>(r.error));
      }
    }
  }
}

nlohmann::json ReachTally::to_json() const {
  nlohmann::json kinds = nlohmann::json::array();
  for (std::size_t k = 0; k < kinds_.size(); ++k) {
    const Counts& counts = kinds_[k];
    const auto& spec = scene_.characters.kinds[k];
    kinds.push_back({{"name", spec.name},
                     {"target", retarget::to_string(spec.target.kind)},
                     {"reach", retarget::to_string(spec.target.reach)},
                     {"targets", counts.targets},
                     {"clamped", counts.clamped},
                     {"dropped", counts.dropped},
                     {"missed", counts.missed},
                     {"mean_effector_error_m", counts.targets ? counts.error_sum / static_cast<double>(counts.targets) : 0.0},
                     {"max_effector_error_m", counts.max_error}});
  }
  nlohmann::json affected = nlohmann::json::array();
  for (std::size_t c = 0; c < characters_.size(); ++c) {
    const std::uint64_t first = data_.characters[c].first_drive;
    const std::uint64_t last = c + 1 < characters_.size() ? data_.characters[c + 1].first_drive : data_.drive_count;
    for (std::uint64_t d = first; d < last; ++d) {
      const Counts& counts = drives_[d];
      const retarget::FitReport* fit = data_.fits.empty() ? nullptr : &data_.fits[d];
      if (!counts.clamped && !counts.dropped && !counts.missed && !(fit && fit->changed)) continue;
      nlohmann::json entry = {{"character", first_character_ + c},
                              {"kind", scene_.characters.kinds[static_cast<std::size_t>(characters_[c].kind)].name},
                              {"drive", d - first},
                              {"frames", counts.targets},
                              {"clamped", counts.clamped},
                              {"dropped", counts.dropped},
                              {"missed", counts.missed}};
      if (fit && fit->changed)
        entry["fit"] = {{"scale", fit->scale},
                        {"moved_m", fit->moved},
                        {"curve_points", fit->samples},
                        {"outside_before", fit->outside_before},
                        {"outside_after", fit->outside_after}};
      affected.push_back(std::move(entry));
    }
  }
  return {{"kinds", kinds}, {"characters_affected", affected.size()}, {"characters", affected}};
}

}  // namespace crowd::tools
