// The camera and light part of a frame's uniforms (shaders/shared/gpu_types.h FrameUniforms),
// shared by the crowd renderer and the benchmark's reference renderers so both draw the same view
// under the same light.
#pragma once
#include <vulkan/vulkan.h>

#include "retarget/scene/scene.h"
#include "shaders/shared/gpu_types.h"

namespace crowd::engine {

// Fills view, projection, view_projection, frustum, camera_position (w: pixels per unit of
// tan(angle)), the light, ground and background colours and the level-of-detail thresholds
// (lod). Leaves time, counts and addresses to the caller.
void fill_view_and_light(gpu::FrameUniforms& uniforms, const retarget::Scene& scene, const retarget::CameraSpec& camera,
                         VkExtent2D extent);

}  // namespace crowd::engine
