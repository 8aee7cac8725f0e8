// The per-frame figures `crowd render` writes into stats.json, and its summary over them. One
// shape serves both a single render and `crowd merge`, which reads the frames back from each
// shard's stats.json and recomputes the summary over all of them.
#pragma once
#include <cstdint>
#include <span>
#include <vector>

#include <nlohmann/json.hpp>

#include "engine/crowd_renderer.h"

namespace crowd::tools {

struct FrameStats {
  int frame = 0;
  double wall_ms = 0.0;
  double compute_ms = 0.0;
  double render_ms = 0.0;
  std::uint64_t characters_drawn = 0, characters_coarse = 0, characters_distant = 0, characters_skinned = 0;
  std::uint64_t capsules_drawn = 0, triangles_drawn = 0;
  std::uint64_t chains_solved = 0;
  double mean_error = 0.0;  // over the frame's solved chains (m)
  double max_error = 0.0;
  double clamped_fraction = 0.0;
  double dropped_fraction = 0.0;
  std::uint64_t missed = 0;
};

FrameStats frame_stats(int frame, double wall_ms, const engine::FrameResult& gpu);
nlohmann::json to_json(const FrameStats& stats);
// Throws retarget::InputError naming `where` and the field when `json` is not a frame entry.
FrameStats frame_stats_from_json(const nlohmann::json& json, const std::string& where);

// One frame rendered in parts by character shards: counts add up, errors and fractions are
// weighted by the chains each part solved, times add up (the machine time the frame cost).
FrameStats combine_frame_parts(std::span<const FrameStats> parts);

// Steady-state figures leave out the first frame, which pays for lavapipe's shader compilation
// at the first draw (when there is more than one frame).
struct Summary {
  double median_wall_ms = 0.0;
  double p95_wall_ms = 0.0;
  double median_compute_ms = 0.0;
  double median_render_ms = 0.0;
  double first_wall_ms = 0.0;
  double mean_error = 0.0;  // over every solved chain of every frame (m)
  double max_error = 0.0;
  double clamped_fraction = 0.0;
  double dropped_fraction = 0.0;
  std::uint64_t missed = 0;  // targets the solver ended farther than the tolerance from
  std::size_t frames_measured = 0;
};

// `warmup`: which frames to leave out of the medians (each process's first, which compiles the
// shaders); empty: the first frame, when there are several.
Summary summarize(std::span<const FrameStats> frames, const std::vector<bool>& warmup = {});

// stats.json's "summary" object.
nlohmann::json summary_json(const Summary& summary, std::size_t frames, double capture_seconds, double total_seconds,
                            const char* note = "medians and p95 leave out the first frame (shader compilation) when "
                                               "there are several");

}  // namespace crowd::tools
