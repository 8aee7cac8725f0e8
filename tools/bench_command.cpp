// `crowd bench [SCENE] --counts ... [--joints ...] [--frame-count N] [--warmup N] [--size WxH]
// [--no-render] -o DIR`: how the cost of a crowd frame grows with the number of characters and
// with the length of the driven chains. For each point: the GPU compute time split into passes
// (rest pose, curve mapping, IK, pose and bone instances), the render time and the whole-frame
// wall time (median and p95), characters and solves per second, the CPU reference's time for
// the same step on one thread and on all, and the memory used. Writes results.json and
// results.csv into DIR, and prints a table. tools/plot_bench.py draws them.
//
// Per-pass GPU times come from the one compute pass stopped after each pass in turn
// (CrowdRenderer::time_compute); each pass's time is the difference of successive medians.
#include <sys/resource.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <fstream>
#include <memory>
#include <optional>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include <nlohmann/json.hpp>

#include "engine/atomic_file.h"
#include "engine/bench_baselines.h"
#include "engine/crowd_renderer.h"
#include "engine/vulkan_error.h"
#include "retarget/scene/crowd.h"
#include "retarget/method/crowd_motion.h"
#include "retarget/scene/input_error.h"
#include "retarget/scene/scene.h"
#include "tools/bench_capture.h"
#include "tools/commands.h"
#include "tools/cpu_crowd_timer.h"
#include "tools/cli_values.h"
#include "tools/frame_statistics.h"
#include "tools/gpu_session.h"
#include "tools/output_folder.h"
#include "tools/progress.h"

namespace crowd::tools {
namespace {

struct BenchOptions {
  std::string scene;
  std::string counts = "100,300,1000,3000,10000,30000,100000,300000,1000000";
  std::string joints;            // empty: no chain-length sweep
  int joints_count = 10000;      // characters in the chain-length sweep
  int frames = 30;
  int warmup = 5;
  std::string size = "1280x720";
  bool no_render = false;
  int cpu_sample = 100000;       // characters the CPU reference is timed on (per-character cost scales)
  std::string capture;           // frame counts for the capture throughput; empty: not measured
  bool baselines = false;        // also time the bare reference kernels and renderers
  std::string output = "bench";
  GpuOptions gpu;
};

std::string cpu_model() {
  std::ifstream in("/proc/cpuinfo");
  std::string line;
  while (std::getline(in, line))
    if (line.rfind("model name", 0) == 0) {
      const auto colon = line.find(':');
      return colon == std::string::npos ? line : line.substr(colon + 2);
    }
  return "unknown";
}

std::string today() {
  const std::time_t now = std::time(nullptr);
  char text[32];
  std::strftime(text, sizeof(text), "%Y-%m-%dT%H:%M:%SZ", std::gmtime(&now));
  return text;
}

double peak_rss_mib() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return static_cast<double>(usage.ru_maxrss) / 1024.0;
}

// The scene at `count` characters on a square grid, with the camera framing the whole crowd, so
// that render times grow with what is drawn, not with what is culled.
retarget::Scene scene_at(retarget::Scene scene, int count) {
  if (!scene.characters.list.empty())
    throw retarget::InputError("crowd bench needs a scene with a character count, not a characters.list");
  scene.characters.count = count;
  auto& layout = scene.characters.layout;
  layout.kind = retarget::LayoutKind::Grid;
  layout.columns = 0;
  const float side = std::sqrt(static_cast<float>(count)) * layout.spacing;
  const float distance = std::max(12.0f, 1.1f * side);
  scene.camera.position = layout.center + glm::vec3(0.0f, 0.45f * distance, distance);
  scene.camera.target = layout.center + glm::vec3(0.0f, 0.5f, 0.0f);
  scene.camera.far_plane = std::max(scene.camera.far_plane, 4.0f * distance);
  scene.ground.size = std::max(scene.ground.size, side);
  scene.overlays.characters.clear();
  return scene;
}

struct Point {
  std::string sweep;  // "count" or "joints"
  int characters = 0;
  int joints = 0;     // joints of the driven chain's kind (sweep "joints": links + 1)
  std::string status = "ok";
  nlohmann::json values;
};

// The bare reference programs (engine/bench_baselines.h) on the same crowd and camera, and each
// product figure as a ratio to its reference or goal: below 1 the product is faster.
void add_baselines(nlohmann::json& v, engine::Context& context, const retarget::Scene& scene,
                   const std::vector<retarget::Character>& characters, std::uint32_t chains, VkExtent2D extent,
                   int frames, bool render) {
  engine::BaselineTimes t;
  try {
    engine::BenchBaselines baselines(context, scene, characters, chains, extent);
    t = baselines.measure(frames);
  } catch (const engine::VulkanError& e) {
    v["baseline_status"] = std::string("does not fit: ") + e.what();
    return;
  }
  const auto ratio = [](double a, double b) { return b > 0.0 ? nlohmann::json(a / b) : nlohmann::json(nullptr); };
  // 0: the reference was not run (its buffers exceed the bound range, or the kind is too large).
  const auto time = [](double ms) { return ms > 0.0 ? nlohmann::json(ms) : nlohmann::json(nullptr); };
  v["baseline_rest_pose_ms"] = time(t.rest_pose_ms);
  v["baseline_two_bone_ms"] = time(t.two_bone_ms);
  v["baseline_capsule_write_ms"] = time(t.capsule_write_ms);
  v["baseline_impostor_draw_ms"] = render ? nlohmann::json(t.impostor_draw_ms) : nlohmann::json(nullptr);
  v["baseline_mesh_draw_ms"] = render ? nlohmann::json(t.mesh_draw_ms) : nlohmann::json(nullptr);
  v["ratio_rest_pose_to_bare"] = ratio(v["gpu_rest_pose_ms"].get<double>(), t.rest_pose_ms);
  v["ratio_ik_to_bare_two_bone"] = ratio(v["gpu_ik_ms"].get<double>(), t.two_bone_ms);
  v["ratio_pose_instances_to_bare_capsule_write"] = ratio(v["gpu_pose_instances_ms"].get<double>(), t.capsule_write_ms);
  v["ratio_compute_to_cpu_all_threads"] =
      ratio(v["gpu_compute_ms_median"].get<double>(), v["cpu_reference_ms_all_threads"].get<double>());
  if (render) {
    const double frame = v["gpu_frame_compute_ms_median"].get<double>() + v["gpu_render_ms_median"].get<double>();
    v["gpu_frame_ms_median"] = frame;
    v["ratio_frame_to_bare_impostors"] = ratio(frame, t.impostor_draw_ms);
    v["ratio_naive_mesh_to_frame"] = ratio(t.mesh_draw_ms, frame);
  }
}

Point measure(const std::string& sweep, const retarget::Scene& scene, engine::Context& context,
              const BenchOptions& options, VkExtent2D extent) {
  Point point;
  point.sweep = sweep;
  point.characters = scene.characters.count;
  point.joints = static_cast<int>(scene.characters.kinds.front().skeleton.joints.size());
  const auto characters = retarget::generate_crowd(scene.characters, scene.seed, scene.motion);
  std::unique_ptr<engine::CrowdRenderer> renderer;
  try {
    renderer = std::make_unique<engine::CrowdRenderer>(context, scene, characters, extent);
  } catch (const retarget::InputError& e) {
    point.status = std::string("does not fit: ") + e.what();
    return point;
  }
  const int first = scene.render.first_frame;
  for (int f = 0; f < options.warmup; ++f) renderer->render_frame(first + f);

  std::vector<double> wall, compute, render;
  engine::FrameResult last;
  for (int f = 0; f < options.frames && !options.no_render; ++f) {
    const auto start = std::chrono::steady_clock::now();
    last = renderer->render_frame(first + options.warmup + f);
    wall.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count());
    compute.push_back(last.compute_ms);
    render.push_back(last.render_ms);
  }
  // Per pass: the compute pass stopped after each pass in turn.
  const std::uint32_t stages[] = {engine::kStageRestPose, engine::kStageMapping, engine::kStageIk, engine::kStageFull};
  double stage_median[4] = {};
  double full_p95 = 0.0;
  for (int s = 0; s < 4; ++s) {
    std::vector<double> times;
    for (int f = 0; f < options.frames; ++f) times.push_back(renderer->time_compute(first + f, stages[s]));
    stage_median[s] = median(times);
    if (s == 3) full_p95 = percentile(times, 0.95);
  }
  const auto drive_results = renderer->read_drive_results();
  std::uint64_t iterations = 0;
  for (const auto& r : drive_results) iterations += r.iterations;
  std::uint64_t bones = 0;
  for (const auto& c : renderer->data().characters) {
    const auto& kind = renderer->data().kinds[c.kind];
    for (std::uint32_t d = 0; d < kind.joints.z; ++d) bones += kind.drives[d].chain_bones;
  }
  const double drives = static_cast<double>(renderer->data().drive_count);
  const double compute_s = stage_median[3] / 1000.0;

  // The CPU reference on a sample of the crowd (its per-character cost is what scales).
  const std::size_t sample = std::min<std::size_t>(characters.size(), static_cast<std::size_t>(options.cpu_sample));
  const retarget::CrowdMotion& motion = renderer->motion();
  CpuCrowdTimer cpu(motion, std::span(characters).first(sample));
  const unsigned threads = std::max(1u, std::thread::hardware_concurrency());
  const float seconds = retarget::frame_seconds(scene.render, first);
  const double cpu_one = cpu.time_frame(seconds, 1) * static_cast<double>(characters.size()) / static_cast<double>(sample);
  const double cpu_all =
      cpu.time_frame(seconds, threads) * static_cast<double>(characters.size()) / static_cast<double>(sample);

  nlohmann::json& v = point.values;
  v["frame_wall_ms_median"] = median(wall);
  v["frame_wall_ms_p95"] = percentile(wall, 0.95);
  v["gpu_render_ms_median"] = median(render);
  v["gpu_render_ms_p95"] = percentile(render, 0.95);
  v["gpu_frame_compute_ms_median"] = median(compute);
  v["gpu_compute_ms_median"] = stage_median[3];
  v["gpu_compute_ms_p95"] = full_p95;
  v["gpu_rest_pose_ms"] = stage_median[0];
  v["gpu_mapping_ms"] = std::max(0.0, stage_median[1] - stage_median[0]);
  v["gpu_ik_ms"] = std::max(0.0, stage_median[2] - stage_median[1]);
  v["gpu_pose_instances_ms"] = std::max(0.0, stage_median[3] - stage_median[2]);
  v["characters_drawn"] = last.visible_characters;
  v["capsules_drawn"] = last.capsules_drawn;
  v["skinned_characters_drawn"] = last.skinned_characters;
  v["triangles_drawn"] = last.triangles;
  v["chains"] = drive_results.size();
  v["ik_iterations"] = iterations;
  v["characters_per_second"] = compute_s > 0 ? static_cast<double>(characters.size()) / compute_s : 0.0;
  v["solves_per_second"] = compute_s > 0 ? drives / compute_s : 0.0;
  // FABRIK's throughput over the IK pass alone: iterations × bones per chain per second.
  const double ik_s = std::max(0.0, stage_median[2] - stage_median[1]) / 1000.0;
  v["bone_iterations_per_second"] =
      ik_s > 0 && iterations > 0 ? static_cast<double>(iterations) * static_cast<double>(bones) / drives / ik_s : 0.0;
  v["ik_solves_per_second"] = ik_s > 0 ? drives / ik_s : 0.0;
  v["cpu_reference_ms_1_thread"] = 1000.0 * cpu_one;
  v["cpu_reference_ms_all_threads"] = 1000.0 * cpu_all;
  v["cpu_reference_threads"] = threads;
  v["cpu_reference_sample"] = sample;
  v["gpu_memory_mib"] = static_cast<double>(renderer->device_bytes()) / (1024.0 * 1024.0);
  v["gpu_bytes_per_character"] = static_cast<double>(renderer->device_bytes()) / static_cast<double>(characters.size());
  v["process_peak_rss_mib"] = peak_rss_mib();
  const auto chains = static_cast<std::uint32_t>(renderer->data().drive_count);
  renderer.reset();  // the baselines' buffers take its place (a million characters fill the device)
  if (options.baselines) add_baselines(v, context, scene, characters, chains, extent, options.frames, !options.no_render);
  return point;
}

retarget::Scene tentacle_scene(const retarget::Scene& base, int links, int count) {
  retarget::Scene scene = base;
  scene.characters.kinds.clear();
  retarget::KindSpec kind;
  kind.skeleton = retarget::make_tentacle(links);
  kind.name = "tentacle-" + std::to_string(links);
  kind.chain = "tentacle";
  scene.characters.kinds.push_back(std::move(kind));
  scene.characters.limbs.clear();
  return scene_at(scene, count);
}

const char* kCsvColumns[] = {"frame_wall_ms_median", "frame_wall_ms_p95", "gpu_compute_ms_median", "gpu_compute_ms_p95",
                             "gpu_rest_pose_ms", "gpu_mapping_ms", "gpu_ik_ms", "gpu_pose_instances_ms",
                             "gpu_render_ms_median", "characters_per_second", "solves_per_second",
                             "bone_iterations_per_second", "cpu_reference_ms_1_thread", "cpu_reference_ms_all_threads",
                             "gpu_memory_mib", "gpu_bytes_per_character", "process_peak_rss_mib", "characters_drawn",
                             "skinned_characters_drawn", "triangles_drawn",
                             // with --baselines
                             "gpu_frame_ms_median", "baseline_rest_pose_ms", "baseline_two_bone_ms",
                             "baseline_capsule_write_ms", "baseline_impostor_draw_ms", "baseline_mesh_draw_ms",
                             "ratio_rest_pose_to_bare", "ratio_ik_to_bare_two_bone",
                             "ratio_pose_instances_to_bare_capsule_write", "ratio_compute_to_cpu_all_threads",
                             "ratio_frame_to_bare_impostors", "ratio_naive_mesh_to_frame"};

std::string csv_of(const std::vector<Point>& points) {
  std::string out = "sweep,characters,joints,status";
  for (const char* c : kCsvColumns) out += std::string(",") + c;
  out += "\n";
  for (const auto& p : points) {
    std::string status = p.status;
    std::replace(status.begin(), status.end(), '"', '\'');
    out += p.sweep + "," + std::to_string(p.characters) + "," + std::to_string(p.joints) + ",\"" + status + "\"";
    for (const char* c : kCsvColumns) {
      out += ",";
      if (p.values.contains(c) && p.values[c].is_number()) {
        std::ostringstream number;
        number << p.values[c].get<double>();
        out += number.str();
      }
    }
    out += "\n";
  }
  return out;
}

void print_row(const Point& p) {
  if (p.status != "ok") {
    std::printf("%-7s %9d %6d  %s\n", p.sweep.c_str(), p.characters, p.joints, p.status.c_str());
    return;
  }
  const auto& v = p.values;
  std::printf("%-7s %9d %6d %9.2f %9.2f %8.2f %8.2f %8.2f %9.2f %11.3g %10.2f %10.2f\n", p.sweep.c_str(), p.characters,
              p.joints, v["frame_wall_ms_median"].get<double>(), v["gpu_compute_ms_median"].get<double>(),
              v["gpu_mapping_ms"].get<double>(), v["gpu_ik_ms"].get<double>(), v["gpu_pose_instances_ms"].get<double>(),
              v["gpu_render_ms_median"].get<double>(), v["solves_per_second"].get<double>(),
              v["cpu_reference_ms_1_thread"].get<double>(), v["cpu_reference_ms_all_threads"].get<double>());
  std::fflush(stdout);
}

int run_bench(const BenchOptions& options) {
  const std::vector<int> counts = parse_integer_list(options.counts, "--counts", 1, retarget::kMaxCharacters, "character counts");
  const std::vector<int> links =
      options.joints.empty() ? std::vector<int>{} : parse_integer_list(options.joints, "--joints", 2, 16, "chain lengths in joints");
  if (options.frames < 1) throw retarget::InputError("--frame-count: expected at least 1");
  if (options.warmup < 0) throw retarget::InputError("--warmup: expected 0 or more");
  if (options.joints_count < 1) throw retarget::InputError("--joints-count: expected at least 1");
  if (options.cpu_sample < 1) throw retarget::InputError("--cpu-sample: expected at least 1");
  const auto size = parse_image_size(options.size, "--size");
  const std::vector<int> capture_counts =
      options.capture.empty() ? std::vector<int>{} : parse_integer_list(options.capture, "--capture", 1, 100000, "frame counts");
  const retarget::Scene base = options.scene.empty() ? retarget::builtin_scene("default") : retarget::load_scene(options.scene);
  if (!base.motion.enabled) throw retarget::InputError("crowd bench needs a scene with a motion section");
  const VkExtent2D extent{static_cast<std::uint32_t>(size.width), static_cast<std::uint32_t>(size.height)};

  auto log = std::make_shared<engine::ValidationLog>();
  {
    auto context = open_context(options.gpu, log);
    OutputFolder output(options.output);
    const auto& facts = context->facts();
    std::printf("device: %s (%s %s)\ncpu:    %s, %u threads\nimage:  %dx%d%s, %d warm-up + %d measured frames\n\n",
                facts.name.c_str(), facts.driver_name.c_str(), facts.driver_info.c_str(), cpu_model().c_str(),
                std::thread::hardware_concurrency(), size.width, size.height, options.no_render ? " (no render)" : "",
                options.warmup, options.frames);
    std::printf("%-7s %9s %6s %9s %9s %8s %8s %8s %9s %11s %10s %10s\n", "sweep", "chars", "joints", "frame ms",
                "compute", "map", "ik", "pose", "render", "solves/s", "cpu 1t ms", "cpu all ms");
    std::vector<Point> points;
    Progress progress("benchmarking", static_cast<int>(counts.size() + links.size()));
    for (const int count : counts) {
      points.push_back(measure("count", scene_at(base, count), *context, options, extent));
      print_row(points.back());
      progress.advance(static_cast<int>(points.size()));
    }
    for (const int n : links) {
      points.push_back(measure("joints", tentacle_scene(base, n, options.joints_count), *context, options, extent));
      print_row(points.back());
      progress.advance(static_cast<int>(points.size()));
    }
    progress.finish();
    nlohmann::json capture = nlohmann::json::array();
    if (!capture_counts.empty()) {
      std::printf("\n");
      capture = measure_capture(*context, base, capture_counts, output.path() / "capture-scratch");
    }

    nlohmann::json results = nlohmann::json::array();
    for (const auto& p : points)
      results.push_back({{"sweep", p.sweep}, {"characters", p.characters}, {"joints", p.joints}, {"status", p.status},
                         {"values", p.values}});
    const nlohmann::json document = {
        {"machine",
         {{"device", facts.name},
          {"driver", facts.driver_name + " " + facts.driver_info},
          {"cpu", cpu_model()},
          {"threads", std::thread::hardware_concurrency()},
          {"width", size.width},
          {"height", size.height},
          {"date", today()}}},
        {"scene", base.name},
        {"frames", options.frames},
        {"warmup", options.warmup},
        {"render", !options.no_render},
        {"method",
         "GPU times from timestamp queries; per-pass compute times are differences of the medians of the compute pass "
         "stopped after each pass; CPU reference timed on cpu_reference_sample characters and scaled to the crowd"},
        {"points", results},
        {"capture", capture}};
    output.write_staged([&] {
      engine::write_file_atomically(output.staged("results.json"), document.dump(2) + "\n");
      engine::write_file_atomically(output.staged("results.csv"), csv_of(points));
    });
    output.commit();
    std::printf("\nwrote %s/results.json and results.csv (plots: tools/plot_bench.py %s)\n",
                output.path().string().c_str(), output.path().string().c_str());
  }
  return validation_verdict(*log);
}

}  // namespace

Command add_bench_command(CLI::App& app) {
  auto* command = app.add_subcommand("bench", "Measure how the frame's cost grows with characters and chain length");
  auto options = std::make_shared<BenchOptions>();
  command->add_option("scene", options->scene, "Scene to scale (default: the built-in default scene)");
  command->add_option("--counts", options->counts, "Character counts, comma-separated")->capture_default_str();
  command->add_option("--joints", options->joints,
                      "Also sweep the chain length: tentacle links, comma-separated (2 … 16), e.g. 2,4,8,16");
  command->add_option("--joints-count", options->joints_count, "Characters in the chain-length sweep")
      ->capture_default_str();
  command->add_option("--frame-count", options->frames, "Measured frames per point")->capture_default_str();
  command->add_option("--warmup", options->warmup, "Frames rendered before measuring")->capture_default_str();
  command->add_option("--size", options->size, "Image size WIDTHxHEIGHT")->capture_default_str();
  command->add_flag("--no-render", options->no_render, "Time the compute pass only");
  command->add_option("--cpu-sample", options->cpu_sample,
                      "Characters the CPU reference is timed on; its time is scaled to the whole crowd")
      ->capture_default_str();
  command->add_flag("--baselines", options->baselines,
                    "Also time bare reference kernels (rest pose, two-bone solve, capsule write), a bare one-draw "
                    "impostor renderer and a naive instanced mesh on the same crowd and camera, and report the "
                    "product's figures as ratios to them");
  command->add_option("--capture", options->capture,
                      "Also measure capture throughput on the scene as given: frame counts, comma-separated (e.g. "
                      "60,600); frames/s rendered alone against rendered and written as PNG")
      ->capture_default_str();
  command->add_option("-o,--output", options->output, "Output folder for results.json and results.csv")
      ->capture_default_str();
  // tools/benchmark.sh passes the full sweep and lets the user's own options override it.
  for (const char* name : {"--counts", "--joints", "--joints-count", "--frame-count", "--warmup", "--size", "--cpu-sample",
                           "--capture", "--output"})
    command->get_option(name)->multi_option_policy(CLI::MultiOptionPolicy::TakeLast);
  add_gpu_options(*command, options->gpu);
  return {command, [options] { return run_bench(*options); }};
}

}  // namespace crowd::tools
