// An offscreen colour + depth target and the host buffer its colour is copied into.
// Colour is R8G8B8A8_SRGB: shaders write linear light, the hardware encodes sRGB, and the bytes
// read back are ready for a PNG.
#pragma once
#include <cstdint>
#include <span>
#include <string>
#include <utility>

#include <vulkan/vulkan.h>

#include "engine/buffer.h"
#include "engine/context.h"
#include "engine/image.h"
#include "engine/pipeline.h"

namespace crowd::engine {

class RenderTarget {
 public:
  static constexpr VkFormat kColorFormat = VK_FORMAT_R8G8B8A8_SRGB;
  static constexpr VkFormat kDepthFormat = VK_FORMAT_D32_SFLOAT;

  RenderTarget(const Context& context, VkExtent2D extent, const std::string& debug_name);

  // A pipeline description that draws into this kind of target (its colour and depth formats).
  static GraphicsPipelineDesc pipeline_desc(std::string vertex_shader, std::string fragment_shader,
                                            VkPipelineLayout layout) {
    GraphicsPipelineDesc desc;
    desc.vertex_shader = std::move(vertex_shader);
    desc.fragment_shader = std::move(fragment_shader);
    desc.layout = layout;
    desc.color_format = kColorFormat;
    desc.depth_format = kDepthFormat;
    return desc;
  }

  VkExtent2D extent() const { return color_.extent(); }

  // Transitions both attachments and begins dynamic rendering, clearing to `clear_color`
  // (linear RGB) and depth 1. Sets the viewport and scissor to the whole target.
  void begin(VkCommandBuffer cmd, const float clear_color[3]) const;
  // Ends rendering and copies the colour into the readback buffer. The caller makes copies
  // visible to the host afterwards (copies_to_host_barrier), once for all of a frame's copies.
  void end_and_copy(VkCommandBuffer cmd) const;
  // Ends rendering and leaves the colour in TRANSFER_SRC_OPTIMAL, visible to copies and blits
  // (the viewer blits it to the swapchain image).
  void end(VkCommandBuffer cmd) const;
  VkImage color_image() const { return color_.get(); }

  // RGBA8 (sRGB-encoded) pixels of the last completed frame, rows top to bottom.
  std::span<const std::uint8_t> pixels() const;

 private:
  Image color_;
  Image depth_;
  Buffer readback_;
};

}  // namespace crowd::engine
