// `crowd render [SCENE] [-o DIR] [--frames A-B] [--size WxH] [--curve CURVE] [--dump-poses FILE] [--video FILE]
//  [--export-bvh DIR] [--export-gltf FILE.glb] [--export-characters A-B]`:
// renders a scene offscreen into numbered PNG frames plus stats.json (per frame: GPU compute and
// render time, characters drawn, effector errors, clamped targets), optionally a pose dump, a
// video and the motion as BVH and glTF (tools/animation_export_command.h), and prints a
// one-paragraph summary.
//
// Order of work, so that bad input costs nothing and leaves nothing behind: parse and validate
// the scene and every option, open Vulkan, prepare the output folder, then render. Every file
// is written under a temporary name and renamed when complete.
#include <algorithm>
#include <cmath>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

#include "engine/atomic_file.h"
#include "engine/crowd_renderer.h"
#include "engine/png_file.h"
#include "retarget/crowd.h"
#include "retarget/input_error.h"
#include "retarget/scene.h"
#include "tools/animation_export_command.h"
#include "tools/commands.h"
#include "tools/frame_capture.h"
#include "tools/frame_range.h"
#include "tools/frame_statistics.h"
#include "tools/gpu_session.h"
#include "tools/output_folder.h"
#include "tools/interruption.h"
#include "tools/output_paths.h"
#include "tools/pose_dump.h"
#include "tools/progress.h"
#include "tools/reach_tally.h"
#include "tools/video_encoder.h"

namespace crowd::tools {

namespace {

struct RenderOptions {
  std::string scene;  // empty: the built-in default scene
  std::string output = "out";
  std::string frames;
  std::string size;
  std::optional<int> characters;
  std::string dump_poses;
  std::string video;
  std::string curve;  // empty: the scene's
  AnimationExportOptions exports;
  GpuOptions gpu;
};

struct FrameRecord {
  int frame = 0;
  double wall_ms = 0.0;
  engine::FrameResult gpu;
};

std::string frame_file_name(int frame) {
  char name[32];
  std::snprintf(name, sizeof(name), kFrameFilePattern, frame);
  return name;
}

retarget::Scene load_and_override(const RenderOptions& options) {
  retarget::Scene scene = options.scene.empty() ? retarget::builtin_scene("default") : retarget::load_scene(options.scene);
  if (!options.curve.empty()) retarget::replace_motion_curve(scene, options.curve);
  if (!options.frames.empty()) {
    const auto range = parse_frame_range(options.frames, "--frames");
    scene.render.first_frame = range.first;
    scene.render.last_frame = range.last;
  }
  if (!options.size.empty()) {
    const auto size = parse_image_size(options.size, "--size");
    scene.render.width = size.width;
    scene.render.height = size.height;
  }
  if (options.characters) {
    if (*options.characters < 1)
      throw retarget::InputError("--characters " + std::to_string(*options.characters) + ": expected a positive count");
    if (*options.characters > retarget::kMaxCharacters)
      throw retarget::InputError("--characters " + std::to_string(*options.characters) + ": at most " +
                                 std::to_string(retarget::kMaxCharacters) + " characters");
    if (!scene.characters.list.empty())
      throw retarget::InputError("--characters " + std::to_string(*options.characters) +
                                 ": this scene places its characters in characters.list; edit the list instead");
    scene.characters.count = *options.characters;
    for (const int index : scene.overlays.characters)
      if (index >= scene.characters.count)
        throw retarget::InputError("--characters " + std::to_string(*options.characters) +
                                   ": overlays.characters selects character " + std::to_string(index) +
                                   ", which would no longer exist");
  }
  return scene;
}

// Steady-state figures leave out the first frame, which pays for lavapipe's shader compilation
// at the first draw (when there is more than one frame).
struct Summary {
  double median_wall_ms = 0.0;
  double p95_wall_ms = 0.0;
  double median_compute_ms = 0.0;
  double median_render_ms = 0.0;
  double first_wall_ms = 0.0;
  double mean_error = 0.0;        // over every solved chain of every frame (m)
  double max_error = 0.0;
  double clamped_fraction = 0.0;
  double dropped_fraction = 0.0;
  std::uint64_t missed = 0;       // targets the solver ended farther than the tolerance from
  std::size_t frames_measured = 0;
};

Summary summarize(const std::vector<FrameRecord>& records) {
  Summary summary;
  if (records.empty()) return summary;
  summary.first_wall_ms = records.front().wall_ms;
  const std::size_t skip = records.size() > 1 ? 1 : 0;
  std::vector<double> wall, compute, render;
  for (std::size_t i = skip; i < records.size(); ++i) {
    wall.push_back(records[i].wall_ms);
    compute.push_back(records[i].gpu.compute_ms);
    render.push_back(records[i].gpu.render_ms);
  }
  summary.median_wall_ms = median(wall);
  summary.p95_wall_ms = percentile(wall, 0.95);
  summary.median_compute_ms = median(compute);
  summary.median_render_ms = median(render);
  summary.frames_measured = wall.size();
  double error_sum = 0.0, clamped = 0.0, dropped = 0.0, drives = 0.0;
  for (const auto& r : records) {
    error_sum += r.gpu.mean_error * static_cast<double>(r.gpu.drives);
    clamped += r.gpu.clamped_fraction * static_cast<double>(r.gpu.drives);
    dropped += r.gpu.dropped_fraction * static_cast<double>(r.gpu.drives);
    drives += static_cast<double>(r.gpu.drives);
    summary.max_error = std::max(summary.max_error, r.gpu.max_error);
    summary.missed += r.gpu.missed;
  }
  if (drives > 0.0) {
    summary.mean_error = error_sum / drives;
    summary.clamped_fraction = clamped / drives;
    summary.dropped_fraction = dropped / drives;
  }
  return summary;
}

nlohmann::json stats_json(const retarget::Scene& scene, const engine::Context& context,
                          const engine::CrowdRenderer& renderer, const std::vector<FrameRecord>& records,
                          const Summary& summary, const ReachTally& reach, double capture_seconds,
                          double total_seconds) {
  nlohmann::json frames = nlohmann::json::array();
  for (const auto& r : records)
    frames.push_back({{"frame", r.frame},
                      {"wall_ms", r.wall_ms},
                      {"gpu_compute_ms", r.gpu.compute_ms},
                      {"gpu_render_ms", r.gpu.render_ms},
                      {"characters_drawn", r.gpu.visible_characters},
                      {"characters_coarse", r.gpu.coarse_characters},
                      {"characters_distant", r.gpu.distant_characters},
                      {"characters_skinned", r.gpu.skinned_characters},
                      {"capsules_drawn", r.gpu.capsules_drawn},
                      {"triangles_drawn", r.gpu.triangles},
                      {"chains_solved", r.gpu.drives},
                      {"mean_effector_error_m", r.gpu.mean_error},
                      {"max_effector_error_m", r.gpu.max_error},
                      {"clamped_fraction", r.gpu.clamped_fraction},
                      {"dropped_fraction", r.gpu.dropped_fraction},
                      {"missed_targets", r.gpu.missed}});
  nlohmann::json kinds = nlohmann::json::array();
  for (const auto& kind : scene.characters.kinds)
    kinds.push_back({{"name", kind.name}, {"joints", kind.skeleton.joints.size()}, {"chain", kind.chain},
                     {"mirror_chain", kind.mirror_chain}});
  nlohmann::json reach_json = reach.to_json();
  const auto& facts = context.facts();
  return {{"scene", scene.name},
          {"seed", scene.seed},
          {"device", facts.name},
          {"driver", facts.driver_name + " " + facts.driver_info},
          {"width", scene.render.width},
          {"height", scene.render.height},
          {"characters", scene.characters.count},
          {"kinds", kinds},
          {"curve", scene.motion.enabled ? nlohmann::json(scene.motion.curve_source) : nlohmann::json(nullptr)},
          {"capsules_max", renderer.data().bone_count},
          {"validation", context.validation_enabled()},
          {"summary",
           {{"frames", records.size()},
            {"frames_measured", summary.frames_measured},
            {"note", "medians and p95 leave out the first frame (shader compilation) when there are several"},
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
            {"capture_frames_per_second", capture_seconds > 0.0 ? static_cast<double>(records.size()) / capture_seconds : 0.0},
            {"total_seconds", total_seconds}}},
          {"reach", reach_json},
          {"frames", frames}};
}

// A bare --video name is written into the output folder beside the frames; a path, where it says.
bool video_in_folder(const std::string& video) {
  const std::filesystem::path path = video;
  return path.is_relative() && !path.has_parent_path();
}

// The names a render writes into its output folder (and owns there: see OutputFolder::commit).
bool is_frame_file_name(const std::string& name) {
  constexpr std::string_view prefix = "frame_", suffix = ".png";
  if (name.size() <= prefix.size() + suffix.size() || !name.starts_with(prefix) || !name.ends_with(suffix)) return false;
  const std::string_view digits = std::string_view(name).substr(prefix.size(), name.size() - prefix.size() - suffix.size());
  return digits.find_first_not_of("0123456789") == std::string_view::npos;
}

// Every output path, before the first frame: each may replace only a regular file, none is one of
// the run's inputs, no two are one file, and none is a file the render itself writes into its
// folder (a dump named frame_00000.png there would replace that frame, or be replaced by it).
void check_render_outputs(const RenderOptions& options, const OutputFolder& output) {
  namespace fs = std::filesystem;
  std::vector<std::pair<std::string, std::string>> files;  // option, path as given
  if (!options.dump_poses.empty()) files.emplace_back("--dump-poses", options.dump_poses);
  if (!options.video.empty() && !video_in_folder(options.video)) files.emplace_back("--video", options.video);
  if (!options.exports.gltf_file.empty()) files.emplace_back("--export-gltf", options.exports.gltf_file);
  const auto canonical = [](const fs::path& p) {
    std::error_code error;
    const fs::path absolute = fs::absolute(p, error);
    const fs::path resolved = fs::weakly_canonical(absolute, error);
    return error ? absolute.lexically_normal() : resolved;
  };
  const fs::path folder = canonical(output.path());
  std::vector<fs::path> seen;
  for (const auto& [option, path] : files) {
    check_output_file(path, option);
    check_not_an_input(path, option);
    const fs::path resolved = canonical(path);
    const std::string name = resolved.filename().string();
    if (resolved.parent_path() == folder &&
        (is_frame_file_name(name) || name == "stats.json" || name.starts_with(".crowd-partial-")))
      throw retarget::InputError(option + " " + path + ": is a file the render writes into its output folder " +
                                 output.path().string() + "; name it otherwise or put it elsewhere");
    for (std::size_t i = 0; i < seen.size(); ++i)
      if (seen[i] == resolved)
        throw retarget::InputError(option + " " + path + ": is also the " + files[i].first + " output");
    seen.push_back(resolved);
  }
  if (!options.video.empty() && video_in_folder(options.video)) {
    if (is_frame_file_name(options.video) || options.video == "stats.json")
      throw retarget::InputError("--video " + options.video + ": is a file the render writes into its output folder");
    check_replaceable_output((output.path() / options.video).string(), "--video");
  }
}

void render_scene(const retarget::Scene& scene, const RenderOptions& options,
                  std::shared_ptr<engine::ValidationLog> log, std::chrono::steady_clock::time_point started) {
  // Everything that can be refused is refused before any work: a missing ffmpeg, no device, a
  // crowd too large for it, an output folder that cannot be written.
  std::optional<std::filesystem::path> ffmpeg;
  if (!options.video.empty()) {
    ffmpeg = find_ffmpeg();
    if (!ffmpeg)
      throw retarget::InputError("--video " + options.video +
                                 ": ffmpeg is not installed (Debian: sudo apt-get install ffmpeg); without "
                                 "--video the PNG frames are written as usual");
  }
  auto context = open_context(options.gpu, std::move(log));
  const auto characters = retarget::generate_crowd(scene.characters, scene.seed, scene.motion);
  const VkExtent2D extent{static_cast<std::uint32_t>(scene.render.width), static_cast<std::uint32_t>(scene.render.height)};
  engine::CrowdRenderer renderer(*context, scene, characters, extent);
  OutputFolder output(options.output);
  check_render_outputs(options, output);
  std::unique_ptr<PoseDump> dump;
  if (!options.dump_poses.empty()) dump = std::make_unique<PoseDump>(options.dump_poses, scene);
  std::unique_ptr<AnimationExport> exports;
  if (options.exports.any() || !options.exports.characters.empty())
    exports = std::make_unique<AnimationExport>(options.exports, scene, characters, output);

  const int frame_count = scene.render.last_frame - scene.render.first_frame + 1;
  ReachTally reach(scene, characters, renderer.data());
  Progress progress("rendering", frame_count);
  std::vector<FrameRecord> records;
  // Declared after `output`, so an interrupted run stops its encoders before the staging goes.
  FrameCapture capture(output, extent.width, extent.height);
  const auto capture_start = std::chrono::steady_clock::now();
  for (int frame = scene.render.first_frame; frame <= scene.render.last_frame; ++frame) {
    throw_if_interrupted();
    const auto frame_start = std::chrono::steady_clock::now();
    FrameRecord record;
    record.frame = frame;
    record.gpu = renderer.render_frame(frame);
    if (record.gpu.non_finite_characters > 0)
      throw std::runtime_error("frame " + std::to_string(frame) + ", character " +
                               std::to_string(record.gpu.first_non_finite) + ": the GPU solve gave a non-finite joint "
                               "position, target or error (" + std::to_string(record.gpu.non_finite_characters) +
                               " characters in this frame); nothing was written");
    record.wall_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - frame_start).count();
    capture.add(frame_file_name(frame), renderer.target().pixels());
    if (scene.motion.enabled) {
      const auto drive_results = renderer.read_drive_results();
      reach.add_frame(drive_results);
      if (dump)
        dump->write_frame(frame, characters, renderer.data().characters, renderer.read_joint_positions(), drive_results);
    } else if (dump) {
      dump->write_frame(frame, characters, renderer.data().characters, renderer.read_joint_positions(), {});
    }
    records.push_back(record);
    progress.advance(static_cast<int>(records.size()));
  }
  capture.finish();
  const double capture_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - capture_start).count();
  progress.finish();
  if (ffmpeg) {
    const std::filesystem::path video = options.video;
    std::fprintf(stderr, "encoding %s with ffmpeg\n", video.string().c_str());
    encode_video(*ffmpeg, output.staged(""), scene.render.first_frame, frame_count, scene.render.fps,
                 video_in_folder(options.video) ? output.staged(video.string()) : video, "--video " + options.video);
  }

  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  const Summary summary = summarize(records);
  const std::string stats = stats_json(scene, *context, renderer, records, summary, reach, capture_seconds, seconds).dump(2) + "\n";
  output.write_staged([&] { engine::write_file_atomically(output.staged("stats.json"), stats); });
  throw_if_interrupted();  // the last moment at which nothing has been moved into place
  output.commit(is_frame_file_name);
  if (dump) dump->commit();
  if (exports) exports->commit();

  std::printf("scene:      %s (%d characters, %zu kinds)\n", scene.name.c_str(), scene.characters.count,
              scene.characters.kinds.size());
  std::printf("device:     %s\n", context->facts().name.c_str());
  std::printf("frames:     %d at %dx%d -> %s/\n", frame_count, scene.render.width, scene.render.height,
              output.path().string().c_str());
  if (records.size() > 1) {
    std::printf("frame time: %.2f ms median, %.2f ms p95 (GPU compute %.2f ms, render %.2f ms), first frame left out\n",
                summary.median_wall_ms, summary.p95_wall_ms, summary.median_compute_ms, summary.median_render_ms);
  } else {
    std::printf("frame time: %.2f ms (GPU compute %.2f ms, render %.2f ms); one frame, so this includes the "
                "driver's shader compilation\n",
                summary.median_wall_ms, summary.median_compute_ms, summary.median_render_ms);
  }
  std::printf("capture:    %.2f s for the frames and their PNG files, %.1f frames/s\n", capture_seconds,
              static_cast<double>(frame_count) / capture_seconds);
  if (scene.motion.enabled) {
    std::printf("effectors:  mean error %.3g m, max %.3g m, %.1f%% of targets clamped to reach", summary.mean_error,
                summary.max_error, 100.0 * summary.clamped_fraction);
    if (summary.dropped_fraction > 0.0) std::printf(", %.1f%% dropped", 100.0 * summary.dropped_fraction);
    std::printf(", %llu missed by more than %g m\n", static_cast<unsigned long long>(summary.missed),
                static_cast<double>(scene.motion.tolerance));
  }
  if (dump) std::printf("poses:      %s\n", dump->path().string().c_str());
  if (ffmpeg) std::printf("video:      %s\n", options.video.c_str());
  if (exports) std::fputs(exports->summary().c_str(), stdout);
  std::printf("total:      %.2f s including start-up and PNG encoding\n", seconds);
}

int run_render(const RenderOptions& options) {
  const auto started = std::chrono::steady_clock::now();
  const retarget::Scene scene = load_and_override(options);
  auto log = std::make_shared<engine::ValidationLog>();
  render_scene(scene, options, log, started);  // every Vulkan object is gone when it returns
  return validation_verdict(*log);
}

}  // namespace

Command add_render_command(CLI::App& app) {
  auto* command = app.add_subcommand("render", "Render a scene offscreen into PNG frames and stats.json");
  auto options = std::make_shared<RenderOptions>();
  command->add_option("scene", options->scene, "Scene file (JSON, see scenes/README.md); default: the built-in default scene");
  command->add_option("-o,--output", options->output, "Output folder (created if missing)")->capture_default_str();
  command->add_option("--frames", options->frames, "Frames to render: FRAME or FIRST-LAST (default: the scene's)");
  command->add_option("--size", options->size, "Image size WIDTHxHEIGHT (default: the scene's)");
  command->add_option("--characters", options->characters, "Override the scene's character count");
  command->add_option("--dump-poses", options->dump_poses,
                      "Write every character's joint positions and targets per frame (FILE.csv: CSV, else JSON lines; "
                      "docs/pose_dump.md)");
  command->add_option("--curve", options->curve,
                      "Play this stored VectorCurve (.json, from crowd curve vectorize) instead of the scene's");
  command->add_option("--video", options->video,
                      "Also encode the frames into a video with ffmpeg (e.g. crowd.mp4; a bare name goes into the "
                      "output folder)");
  add_animation_export_options(*command, options->exports);
  add_gpu_options(*command, options->gpu);
  return {command, [options] { return run_render(*options); }};
}

}  // namespace crowd::tools
