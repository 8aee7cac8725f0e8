// Dear ImGui (Debian's libimgui-dev 1.86) on the viewer's window: its GLFW backend for keyboard
// and text input, its Vulkan backend drawing in the presenter's overlay render pass.
//
// The pointer is fed from the viewer's own mouse state every frame (set_pointer), so scripted
// input (`crowd view --script`) reaches the HUD exactly as a real mouse does.
#pragma once
#include <cstdint>

#include <glm/vec2.hpp>
#include <vulkan/vulkan.h>

#include "engine/context.h"
#include "engine/unique_handle.h"
#include "engine/viewer/window.h"

namespace crowd::engine::viewer {

class HudBackend {
 public:
  // `image_count`: ImGui keeps one vertex buffer per image, at least as many as frames in flight.
  HudBackend(const Context& context, Window& window, VkRenderPass render_pass, std::uint32_t image_count);
  ~HudBackend();
  HudBackend(const HudBackend&) = delete;
  HudBackend& operator=(const HudBackend&) = delete;

  // Starts an ImGui frame with the pointer at `position` (window pixels), `buttons` down (bit i:
  // button i; the caller includes buttons pressed and already released since the last frame, so
  // a quick click still reaches ImGui) and `wheel` steps scrolled since the last frame.
  void new_frame(glm::vec2 position, std::uint32_t buttons, float wheel);
  // Ends the frame and records its draw data (inside the overlay render pass).
  void render(VkCommandBuffer cmd);

  // Whether the HUD was using the pointer or the keyboard in the last frame (then the 3D view
  // must not).
  bool wants_mouse() const;
  bool wants_keyboard() const;

 private:
  const Context& context_;
  UniqueHandle<VkDescriptorPool> pool_;
};

}  // namespace crowd::engine::viewer
