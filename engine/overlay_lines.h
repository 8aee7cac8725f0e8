// The overlays of a scene (scenes/README.md, "overlays"): for each selected character, its mapped
// curve (the stored curve carried through its grid mapping, before the reach clamp) and its
// target surface grid, plus the stored curve itself at the first selected character's chain
// root. They do not move (the mapping is fixed per character), so the lines are built on the
// CPU with the reference code (retarget/method/grid_mapping.h), when the selection changes, and drawn
// as one line list by a pipeline made once.
#pragma once
#include <cstdint>
#include <span>
#include <vector>

#include <glm/vec4.hpp>
#include <vulkan/vulkan.h>

#include "engine/buffer.h"
#include "engine/context.h"
#include "engine/unique_handle.h"
#include "retarget/scene/crowd.h"
#include "retarget/method/crowd_motion.h"
#include "retarget/scene/scene.h"
#include "shaders/shared/gpu_types.h"

namespace crowd::engine {

using gpu::LineVertex;  // shaders/shared/gpu_types.h

// The overlay line list (pairs of vertices) for `scene`'s selected characters.
std::vector<LineVertex> overlay_line_vertices(const retarget::Scene& scene, const retarget::CrowdMotion& motion,
                                              std::span<const retarget::Character> characters);

class OverlayLines {
 public:
  // `set_layout` is the crowd frame's descriptor set layout (the lines read FrameUniforms). The
  // pipeline is made once; the lines come from set_lines.
  OverlayLines(const Context& context, VkDescriptorSetLayout set_layout);
  // Replaces the lines with those of `scene`'s overlays (none without a motion or a selection).
  // The GPU must be done with the old ones.
  void set_lines(const retarget::Scene& scene, const retarget::CrowdMotion& motion,
                 std::span<const retarget::Character> characters);
  // Inside the crowd's rendering, with its descriptor set bound at set 0 of a compatible layout.
  void draw(VkCommandBuffer cmd, VkDescriptorSet set) const;

 private:
  const Context& context_;
  std::uint32_t vertex_count_ = 0;
  Buffer vertices_;
  UniqueHandle<VkPipelineLayout> layout_;
  UniqueHandle<VkPipeline> pipeline_;
};

}  // namespace crowd::engine
