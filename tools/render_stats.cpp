#include "tools/render_stats.h"

#include <algorithm>

#include "retarget/scene/input_error.h"
#include "tools/frame_statistics.h"

namespace crowd::tools {

FrameStats frame_stats(int frame, double wall_ms, const engine::FrameResult& gpu) {
  FrameStats s;
  s.frame = frame;
  s.wall_ms = wall_ms;
  s.compute_ms = gpu.compute_ms;
  s.render_ms = gpu.render_ms;
  s.characters_drawn = gpu.visible_characters;
  s.characters_coarse = gpu.coarse_characters;
  s.characters_distant = gpu.distant_characters;
  s.characters_skinned = gpu.skinned_characters;
  s.capsules_drawn = gpu.capsules_drawn;
  s.triangles_drawn = gpu.triangles;
  s.chains_solved = gpu.drives;
  s.mean_error = gpu.mean_error;
  s.max_error = gpu.max_error;
  s.clamped_fraction = gpu.clamped_fraction;
  s.dropped_fraction = gpu.dropped_fraction;
  s.missed = gpu.missed;
  return s;
}

nlohmann::json to_json(const FrameStats& s) {
  return {{"frame", s.frame},
          {"wall_ms", s.wall_ms},
          {"gpu_compute_ms", s.compute_ms},
          {"gpu_render_ms", s.render_ms},
          {"characters_drawn", s.characters_drawn},
          {"characters_coarse", s.characters_coarse},
          {"characters_distant", s.characters_distant},
          {"characters_skinned", s.characters_skinned},
          {"capsules_drawn", s.capsules_drawn},
          {"triangles_drawn", s.triangles_drawn},
          {"chains_solved", s.chains_solved},
          {"mean_effector_error_m", s.mean_error},
          {"max_effector_error_m", s.max_error},
          {"clamped_fraction", s.clamped_fraction},
          {"dropped_fraction", s.dropped_fraction},
          {"missed_targets", s.missed}};
}

FrameStats frame_stats_from_json(const nlohmann::json& json, const std::string& where) {
  const auto get = [&](const char* name, auto& value) {
    if (!json.is_object() || !json.contains(name)) throw retarget::InputError(where + ": missing field \"" + name + "\"");
    try {
      json.at(name).get_to(value);
    } catch (const nlohmann::json::exception&) {
      throw retarget::InputError(where + ": field \"" + std::string(name) + "\" has the wrong type");
    }
  };
  FrameStats s;
  get("frame", s.frame);
  get("wall_ms", s.wall_ms);
  get("gpu_compute_ms", s.compute_ms);
  get("gpu_render_ms", s.render_ms);
  get("characters_drawn", s.characters_drawn);
  get("characters_coarse", s.characters_coarse);
  get("characters_distant", s.characters_distant);
  get("characters_skinned", s.characters_skinned);
  get("capsules_drawn", s.capsules_drawn);
  get("triangles_drawn", s.triangles_drawn);
  get("chains_solved", s.chains_solved);
  get("mean_effector_error_m", s.mean_error);
  get("max_effector_error_m", s.max_error);
  get("clamped_fraction", s.clamped_fraction);
  get("dropped_fraction", s.dropped_fraction);
  get("missed_targets", s.missed);
  return s;
}

FrameStats combine_frame_parts(std::span<const FrameStats> parts) {
  FrameStats sum;
  if (parts.empty()) return sum;
  sum.frame = parts.front().frame;
  double error = 0.0, clamped = 0.0, dropped = 0.0;
  for (const FrameStats& p : parts) {
    sum.wall_ms += p.wall_ms;
    sum.compute_ms += p.compute_ms;
    sum.render_ms += p.render_ms;
    sum.characters_drawn += p.characters_drawn;
    sum.characters_coarse += p.characters_coarse;
    sum.characters_distant += p.characters_distant;
    sum.characters_skinned += p.characters_skinned;
    sum.capsules_drawn += p.capsules_drawn;
    sum.triangles_drawn += p.triangles_drawn;
    sum.chains_solved += p.chains_solved;
    const auto chains = static_cast<double>(p.chains_solved);
    error += p.mean_error * chains;
    clamped += p.clamped_fraction * chains;
    dropped += p.dropped_fraction * chains;
    sum.max_error = std::max(sum.max_error, p.max_error);
    sum.missed += p.missed;
  }
  if (sum.chains_solved > 0) {
    const auto chains = static_cast<double>(sum.chains_solved);
    sum.mean_error = error / chains;
    sum.clamped_fraction = clamped / chains;
    sum.dropped_fraction = dropped / chains;
  }
  return sum;
}

Summary summarize(std::span<const FrameStats> frames, const std::vector<bool>& warmup) {
  Summary summary;
  if (frames.empty()) return summary;
  summary.first_wall_ms = frames.front().wall_ms;
  std::vector<double> wall, compute, render;
  for (std::size_t i = 0; i < frames.size(); ++i) {
    const bool left_out = warmup.empty() ? i == 0 && frames.size() > 1 : i < warmup.size() && warmup[i];
    if (left_out) continue;
    wall.push_back(frames[i].wall_ms);
    compute.push_back(frames[i].compute_ms);
    render.push_back(frames[i].render_ms);
  }
  summary.median_wall_ms = median(wall);
  summary.p95_wall_ms = percentile(wall, 0.95);
  summary.median_compute_ms = median(compute);
  summary.median_render_ms = median(render);
  summary.frames_measured = wall.size();
  double error_sum = 0.0, clamped = 0.0, dropped = 0.0, chains = 0.0;
  for (const FrameStats& f : frames) {
    const auto n = static_cast<double>(f.chains_solved);
    error_sum += f.mean_error * n;
    clamped += f.clamped_fraction * n;
    dropped += f.dropped_fraction * n;
    chains += n;
    summary.max_error = std::max(summary.max_error, f.max_error);
    summary.missed += f.missed;
  }
  if (chains > 0.0) {
    summary.mean_error = error_sum / chains;
    summary.clamped_fraction = clamped / chains;
    summary.dropped_fraction = dropped / chains;
  }
  return summary;
}

nlohmann::json summary_json(const Summary& summary, std::size_t frames, double capture_seconds, double total_seconds,
                            const char* note) {
  return {{"frames", frames},
          {"frames_measured", summary.frames_measured},
          {"note", note},
          {"first_frame_wall_ms", summary.first_wall_ms},
          {"median_wall_ms", summary.median_wall_ms},
          {"p95_wall_ms", summary.p95_wall_ms},
          {"median_gpu_compute_ms", summary.median_compute_ms},
          {"median_gpu_render_ms", summary.median_render_ms},
          {"mean_effector_error_m", summary.mean_error},
          {"max_effector_error_m", summary.max_error},
          {"clamped_fraction", summary.clamped_fraction},
          {"dropped_fraction", summary.dropped_fraction},
          {"missed_targets", summary.missed},
          {"missed_note", "a target is missed when the solved effector ends farther than motion.tolerance from it"},
          {"capture_seconds", capture_seconds},
          {"capture_note", "from the first frame's start until every frame's PNG is written (encoding overlaps rendering)"},
          {"capture_frames_per_second", capture_seconds > 0.0 ? static_cast<double>(frames) / capture_seconds : 0.0},
          {"total_seconds", total_seconds}};
}

}  // namespace crowd::tools
