// `crowd bench --capture N,…`: the offscreen capture's throughput. The scene as given (its own
// camera, size and crowd) renders N frames alone, then the same N frames again written as PNG
// files exactly as `crowd render` writes them (FrameCapture: encoding on worker threads while the
// next frame renders), into a folder that is removed afterwards. The ratio of the two frame
// rates is what capture costs over rendering.
#pragma once
#include <filesystem>
#include <vector>

#include <nlohmann/json.hpp>

#include "engine/context.h"
#include "retarget/scene/scene.h"

namespace crowd::tools {

// One entry per frame count: frames, render-alone and capture seconds and frames/s, their ratio,
// and the PNG bytes written. `scratch` is created for the frames and removed.
nlohmann::json measure_capture(engine::Context& context, const retarget::Scene& scene,
                               const std::vector<int>& frame_counts, const std::filesystem::path& scratch);

}  // namespace crowd::tools
