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
#include "retarget/scene/crowd.h"
#include "retarget/scene/input_error.h"
#include "retarget/scene/scene.h"
#include "tools/animation_export_command.h"
#include "tools/commands.h"
#include "tools/frame_capture.h"
#include "tools/cli_values.h"
#include "tools/frame_statistics.h"
#include "tools/gpu_session.h"
#include "tools/output_folder.h"
#include "tools/interruption.h"
#include "tools/output_paths.h"
#include "tools/file_checksum.h"
#include "tools/frame_files.h"
#include "tools/pose_dump.h"
#include "tools/progress.h"
#include "tools/reach_tally.h"
#include "tools/render_stats.h"
#include "tools/shard.h"
#include "tools/shard_manifest.h"
#include "tools/version.h"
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
  std::string shard;  // "I/N"; empty: the whole job
  std::string shard_by = "frames";
  AnimationExportOptions exports;
  GpuOptions gpu;
};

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

nlohmann::json stats_json(const retarget::Scene& scene, const engine::Context& context,
                          const engine::CrowdRenderer& renderer, const std::vector<FrameStats>& records,
                          const ReachTally& reach, double capture_seconds, double total_seconds) {
  nlohmann::json frames = nlohmann::json::array();
  for (const auto& r : records) frames.push_back(to_json(r));
  nlohmann::json kinds = nlohmann::json::array();
  for (const auto& kind : scene.characters.kinds)
    kinds.push_back({{"name", kind.name}, {"joints", kind.skeleton.joints.size()}, {"chain", kind.chain},
                     {"mirror_chain", kind.mirror_chain}});
  const auto& facts = context.facts();
  return {{"scene", scene.name},
          {"seed", scene.seed},
          {"device", facts.name},
          {"driver", facts.driver_name + " " + facts.driver_info},
          {"width", scene.render.width},
          {"height", scene.render.height},
          {"characters", renderer.data().characters.size()},
          {"kinds", kinds},
          {"curve", scene.motion.enabled ? nlohmann::json(scene.motion.curve_source) : nlohmann::json(nullptr)},
          {"capsules_max", renderer.data().bone_count},
          {"validation", context.validation_enabled()},
          {"summary", summary_json(summarize(records), records.size(), capture_seconds, total_seconds)},
          {"reach", reach.to_json()},
          {"frames", frames}};
}

// A bare --video name is written into the output folder beside the frames; a path, where it says.
bool video_in_folder(const std::string& video) {
  const std::filesystem::path path = video;
  return path.is_relative() && !path.has_parent_path();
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
    const fs::path video = canonical(output.path() / options.video);
    for (std::size_t i = 0; i < seen.size(); ++i)
      if (seen[i] == video) throw retarget::InputError("--video " + options.video + ": is also the " + files[i].first + " output");
    check_replaceable_output((output.path() / options.video).string(), "--video");
  }
}

// What a shard's manifest says about the job it is part of: everything that changes the output,
// so that merge refuses shards of different jobs. The scene and curve files by checksum (their
// paths may differ between machines), what they load into the crowd's kinds and curve by the
// checksum of the packed data, and the options.
nlohmann::json shard_job(const retarget::Scene& scene, const RenderOptions& options, const Shard& shard,
                         const engine::CrowdGpuData& data, int character_count) {
  const auto file_crc = [](const std::string& path) -> nlohmann::json {
    if (path.empty()) return nullptr;
    return checksum_text(checksum_file(path).crc32);
  };
  const auto bytes = [](const auto& values) {
    return std::string_view(reinterpret_cast<const char*>(values.data()), values.size() * sizeof(values[0]));
  };
  std::uint32_t crc = crc32_update(0, bytes(data.skeleton));
  crc = crc32_update(crc, bytes(data.kinds));
  crc = crc32_update(crc, bytes(data.chain_joints));
  crc = crc32_update(crc, bytes(data.curve));
  crc = crc32_update(crc, std::string_view(reinterpret_cast<const char*>(&data.motion), sizeof(data.motion)));
  return {{"crowd_version", CROWD_VERSION},
          {"scene", scene.name},
          {"scene_file_crc32", options.scene.empty() ? nlohmann::json("built-in") : file_crc(options.scene)},
          {"curve_file_crc32", file_crc(options.curve)},
          {"kinds_and_curve_crc32", checksum_text(crc)},
          {"seed", scene.seed},
          {"frames", {scene.render.first_frame, scene.render.last_frame}},
          {"size", {scene.render.width, scene.render.height}},
          {"fps", scene.render.fps},
          {"characters", character_count},
          {"shards", shard.count},
          {"shard_by", to_string(shard.by)},
          {"dump_poses", options.dump_poses.empty() ? nlohmann::json(nullptr) : nlohmann::json(options.dump_poses)},
          {"video", options.video.empty() ? nlohmann::json(nullptr) : nlohmann::json(options.video)}};
}

// What a shard may not do, refused before any work: it writes only into its own folder, so files
// are bare names placed there, and what needs the whole job (a video, exports) is merge's or a
// single run's.
void check_shard_options(const RenderOptions& options, const Shard& shard) {
  const std::string where = "--shard " + options.shard;
  if (!options.dump_poses.empty() && std::filesystem::path(options.dump_poses).has_parent_path())
    throw retarget::InputError("--dump-poses " + options.dump_poses + ": with " + where +
                               " the dump goes into the shard's folder; give a bare file name (e.g. poses.csv)");
  if (!options.video.empty()) {
    if (!video_in_folder(options.video))
      throw retarget::InputError("--video " + options.video + ": with " + where +
                                 " the video is made by crowd merge in the output folder; give a bare file name");
    if (shard.by == ShardBy::Characters)
      throw retarget::InputError("--video " + options.video + ": character shards render no frames (each draws only "
                                 "part of the crowd); shard by frames for a video");
  }
  if (!options.dump_poses.empty() && options.dump_poses == options.video)
    throw retarget::InputError("--video " + options.video + ": is also the --dump-poses output");
  if (options.dump_poses == kManifestName)
    throw retarget::InputError("--dump-poses " + options.dump_poses + ": is the shard's manifest; name the dump otherwise");
  if (options.exports.any() || !options.exports.characters.empty())
    throw retarget::InputError(where + ": --export-bvh, --export-gltf and --export-characters are not merged across "
                               "shards; export from a single run (--export-characters picks a range of characters)");
}

void render_scene(const retarget::Scene& scene, const RenderOptions& options, const std::optional<Shard>& shard,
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
  // A shard takes its part of the frames, or of the characters (and writes no frames: a picture
  // of part of a crowd is not part of the picture).
  int first_frame = scene.render.first_frame, last_frame = scene.render.last_frame;
  IndexRange character_part{0, scene.characters.count};
  retarget::Scene shard_scene = scene;
  if (shard && shard->by == ShardBy::Frames) {
    const IndexRange part = shard_part(*shard, first_frame, last_frame - first_frame + 1);
    first_frame = part.first;
    last_frame = part.first + part.count - 1;
  } else if (shard) {
    character_part = shard_part(*shard, 0, scene.characters.count);
    shard_scene.overlays.characters.clear();  // crowd indices; the shard's renderer numbers from 0
  }
  const bool write_frames = !shard || shard->by == ShardBy::Frames;
  auto context = open_context(options.gpu, std::move(log));
  const auto crowd = retarget::generate_crowd(scene.characters, scene.seed, scene.motion);
  const std::span<const retarget::Character> characters =
      std::span(crowd).subspan(static_cast<std::size_t>(character_part.first), static_cast<std::size_t>(character_part.count));
  const VkExtent2D extent{static_cast<std::uint32_t>(scene.render.width), static_cast<std::uint32_t>(scene.render.height)};
  engine::CrowdRenderer renderer(*context, shard_scene, characters, extent);
  const std::filesystem::path folder =
      shard ? std::filesystem::path(options.output) / shard_folder_name(shard->index, shard->count) : std::filesystem::path(options.output);
  if (shard) {
    std::error_code error;
    if (std::filesystem::is_symlink(std::filesystem::symlink_status(folder, error)))
      throw retarget::InputError(folder.string() + ": is a symbolic link; a shard writes only into a folder of its own "
                                 "inside " + options.output);
  }
  OutputFolder output(folder);
  RenderOptions checked = options;
  // A bare --dump-poses name goes into the output folder, as a bare --video name does; a path
  // (./poses.csv, /tmp/poses.csv) is where it says.
  if (!options.dump_poses.empty() && !std::filesystem::path(options.dump_poses).has_parent_path())
    checked.dump_poses = (folder / options.dump_poses).string();
  if (shard) checked.video.clear();  // merge makes it
  check_render_outputs(checked, output);
  std::unique_ptr<PoseDump> dump;
  if (!checked.dump_poses.empty())
    dump = std::make_unique<PoseDump>(checked.dump_poses, scene, static_cast<std::size_t>(character_part.first));
  std::unique_ptr<AnimationExport> exports;
  if (options.exports.any() || !options.exports.characters.empty())
    exports = std::make_unique<AnimationExport>(options.exports, scene, crowd, output);

  const int frame_count = last_frame - first_frame + 1;
  ReachTally reach(scene, characters, renderer.data(), static_cast<std::size_t>(character_part.first));
  Progress progress("rendering", frame_count);
  std::vector<FrameStats> records;
  std::vector<std::string> written;  // the shard's files, for its manifest
  // Declared after `output`, so an interrupted run stops its encoders before the staging goes.
  FrameCapture capture(output, extent.width, extent.height);
  const auto capture_start = std::chrono::steady_clock::now();
  for (int frame = first_frame; frame <= last_frame; ++frame) {
    throw_if_interrupted();
    const auto frame_start = std::chrono::steady_clock::now();
    const engine::FrameResult gpu = renderer.render_frame(frame);
    if (gpu.non_finite_characters > 0)
      throw std::runtime_error("frame " + std::to_string(frame) + ", character " +
                               std::to_string(static_cast<std::int64_t>(character_part.first) + gpu.first_non_finite) +
                               ": the GPU solve gave a non-finite joint position, target or error (" +
                               std::to_string(gpu.non_finite_characters) + " characters in this frame); nothing was written");
    const double wall_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - frame_start).count();
    if (write_frames) {
      capture.add(frame_file_name(frame), renderer.target().pixels());
      written.push_back(frame_file_name(frame));
    }
    if (scene.motion.enabled) {
      const auto drive_results = renderer.read_drive_results();
      reach.add_frame(drive_results);
      if (dump)
        dump->write_frame(frame, characters, renderer.data().characters, renderer.read_joint_positions(), drive_results);
    } else if (dump) {
      dump->write_frame(frame, characters, renderer.data().characters, renderer.read_joint_positions(), {});
    }
    records.push_back(frame_stats(frame, wall_ms, gpu));
    progress.advance(static_cast<int>(records.size()));
  }
  capture.finish();
  const double capture_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - capture_start).count();
  progress.finish();
  if (ffmpeg && !shard) {
    const std::filesystem::path video = options.video;
    std::fprintf(stderr, "encoding %s with ffmpeg\n", video.string().c_str());
    encode_video(*ffmpeg, output.staged(""), first_frame, frame_count, scene.render.fps,
                 video_in_folder(options.video) ? output.staged(video.string()) : video, "--video " + options.video);
  }

  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  const std::string stats = stats_json(scene, *context, renderer, records, reach, capture_seconds, seconds).dump(2) + "\n";
  output.write_staged([&] { engine::write_file_atomically(output.staged("stats.json"), stats); });
  written.push_back("stats.json");
  throw_if_interrupted();  // the last moment at which nothing has been moved into place
  // A shard's old manifest goes before its files are replaced: a run killed between the two
  // leaves a shard that merge calls incomplete, not one whose manifest describes other files.
  if (shard) std::filesystem::remove(folder / kManifestName);
  output.commit(is_frame_file_name);
  if (dump) dump->commit();
  if (exports) exports->commit();
  if (shard) {
    if (dump) written.push_back(options.dump_poses);
    ShardManifest manifest;
    manifest.job = shard_job(scene, options, *shard, renderer.data(), scene.characters.count);
    manifest.shard = *shard;
    manifest.first_frame = first_frame;
    manifest.last_frame = last_frame;
    manifest.first_character = character_part.first;
    manifest.characters = character_part.count;
    write_shard_manifest(folder, manifest, written);
  }

  const Summary summary = summarize(records);
  std::printf("scene:      %s (%d characters, %zu kinds)\n", scene.name.c_str(), scene.characters.count,
              scene.characters.kinds.size());
  if (shard)
    std::printf("shard:      %d of %d by %s: %s %d-%d\n", shard->index, shard->count, to_string(shard->by).c_str(),
                to_string(shard->by).c_str(), shard->by == ShardBy::Frames ? first_frame : character_part.first,
                shard->by == ShardBy::Frames ? last_frame : character_part.first + character_part.count - 1);
  std::printf("device:     %s\n", context->facts().name.c_str());
  if (write_frames)
    std::printf("frames:     %d at %dx%d -> %s/\n", frame_count, scene.render.width, scene.render.height,
                output.path().string().c_str());
  else
    std::printf("frames:     %d solved for characters %d-%d, no images (a character shard) -> %s/\n", frame_count,
                character_part.first, character_part.first + character_part.count - 1, output.path().string().c_str());
  if (records.size() > 1) {
    std::printf("frame time: %.2f ms median, %.2f ms p95 (GPU compute %.2f ms, render %.2f ms), first frame left out\n",
                summary.median_wall_ms, summary.p95_wall_ms, summary.median_compute_ms, summary.median_render_ms);
  } else {
    std::printf("frame time: %.2f ms (GPU compute %.2f ms, render %.2f ms); one frame, so this includes the "
                "driver's shader compilation\n",
                summary.median_wall_ms, summary.median_compute_ms, summary.median_render_ms);
  }
  if (write_frames)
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
  if (ffmpeg && !shard) std::printf("video:      %s\n", options.video.c_str());
  if (ffmpeg && shard) std::printf("video:      %s, made by crowd merge %s\n", options.video.c_str(), options.output.c_str());
  if (exports) std::fputs(exports->summary().c_str(), stdout);
  std::printf("total:      %.2f s including start-up and PNG encoding\n", seconds);
}

int run_render(const RenderOptions& options) {
  const auto started = std::chrono::steady_clock::now();
  std::optional<Shard> shard;
  if (!options.shard.empty()) {
    shard = parse_shard(options.shard, options.shard_by);
    check_shard_options(options, *shard);
  } else if (options.shard_by != "frames") {
    throw retarget::InputError("--shard-by " + options.shard_by + ": needs --shard I/N");
  }
  const retarget::Scene scene = load_and_override(options);
  auto log = std::make_shared<engine::ValidationLog>();
  render_scene(scene, options, shard, log, started);  // every Vulkan object is gone when it returns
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
                      "docs/pose_dump.md; a bare name goes into the output folder, like --video's)");
  command->add_option("--curve", options->curve,
                      "Play this stored VectorCurve (.json, from crowd curve vectorize) instead of the scene's");
  command->add_option("--video", options->video,
                      "Also encode the frames into a video with ffmpeg (e.g. crowd.mp4; a bare name goes into the "
                      "output folder)");
  command->add_option("--shard", options->shard,
                      "Render only shard I of N (I/N, from 0) into OUTPUT/shard-I-of-N/ with a manifest, for crowd merge "
                      "(docs/farm.md)");
  command->add_option("--shard-by", options->shard_by,
                      "How --shard splits the job: frames (a frame range each) or characters (a character range each, "
                      "solved and dumped with --dump-poses, no images)")
      ->capture_default_str();
  add_animation_export_options(*command, options->exports);
  add_gpu_options(*command, options->gpu);
  return {command, [options] { return run_render(*options); }};
}

}  // namespace crowd::tools
