#include "tools/bench_capture.h"

#include <chrono>
#include <cstdio>
#include <string>

#include "engine/crowd_renderer.h"
#include "retarget/scene/crowd.h"
#include "tools/frame_capture.h"
#include "tools/interruption.h"
#include "tools/output_folder.h"

namespace crowd::tools {

namespace {
double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

std::uintmax_t bytes_in(const std::filesystem::path& folder) {
  std::uintmax_t total = 0;
  for (const auto& entry : std::filesystem::recursive_directory_iterator(folder))
    if (entry.is_regular_file()) total += entry.file_size();
  return total;
}
}  // namespace

nlohmann::json measure_capture(engine::Context& context, const retarget::Scene& scene,
                               const std::vector<int>& frame_counts, const std::filesystem::path& scratch) {
  const auto characters = retarget::generate_crowd(scene.characters, scene.seed, scene.motion);
  const VkExtent2D extent{static_cast<std::uint32_t>(scene.render.width), static_cast<std::uint32_t>(scene.render.height)};
  engine::CrowdRenderer renderer(context, scene, characters, extent);
  const int first = scene.render.first_frame;
  renderer.render_frame(first);  // the driver compiles its shaders at the first frame: not timed

  nlohmann::json results = nlohmann::json::array();
  for (const int count : frame_counts) {
    auto start = std::chrono::steady_clock::now();
    for (int f = 0; f < count; ++f) {
      throw_if_interrupted();
      renderer.render_frame(first + f);
    }
    const double alone = seconds_since(start);

    OutputFolder output(scratch);  // never committed: its frames go when it does
    std::uintmax_t bytes = 0;
    double captured = 0.0;
    {
      FrameCapture capture(output, extent.width, extent.height);
      start = std::chrono::steady_clock::now();
      char name[32];
      for (int f = 0; f < count; ++f) {
        throw_if_interrupted();
        renderer.render_frame(first + f);
        std::snprintf(name, sizeof(name), "frame_%05d.png", first + f);
        capture.add(name, renderer.target().pixels());
      }
      capture.finish();
      captured = seconds_since(start);
    }
    bytes = bytes_in(output.staged(""));
    const double alone_fps = count / alone, capture_fps = count / captured;
    std::printf("capture %4d frames %dx%d: render alone %.1f frames/s, render + PNG %.1f frames/s (%.2f×), %.0f KiB a frame\n",
                count, scene.render.width, scene.render.height, alone_fps, capture_fps, capture_fps / alone_fps,
                static_cast<double>(bytes) / count / 1024.0);
    std::fflush(stdout);
    results.push_back({{"frames", count},
                       {"width", scene.render.width},
                       {"height", scene.render.height},
                       {"characters", scene.characters.count},
                       {"render_alone_seconds", alone},
                       {"render_alone_frames_per_second", alone_fps},
                       {"capture_seconds", captured},
                       {"capture_frames_per_second", capture_fps},
                       {"capture_to_render_ratio", capture_fps / alone_fps},
                       {"png_bytes_per_frame", static_cast<double>(bytes) / count}});
  }
  return results;
}

}  // namespace crowd::tools
