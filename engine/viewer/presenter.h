// Frames in flight on the swapchain. Each frame slot owns a command buffer, a fence and an
// "image acquired" semaphore; each swapchain image owns its "rendering done" semaphore (a
// presented image's semaphore may be reused only once that image is acquired again).
//
//   begin_frame: wait for the slot's previous frame, acquire an image
//   (caller records the crowd into the offscreen target)
//   blit: offscreen colour (the caller keeps it at the swapchain's extent) → swapchain image
//   begin_overlay_pass / end_overlay_pass: the HUD's render pass on the swapchain image
//   end_frame: optional screenshot copy, submit, present
//
// Resizes and minimising are handled here: a frame that cannot be presented is skipped and the
// swapchain rebuilt for the window's current size.
#pragma once
#include <array>
#include <cstdint>
#include <memory>
#include <optional>
#include <vector>

#include <vulkan/vulkan.h>

#include "engine/buffer.h"
#include "engine/commands.h"
#include "engine/context.h"
#include "engine/png_file.h"
#include "engine/unique_handle.h"
#include "engine/viewer/swapchain.h"
#include "engine/viewer/window.h"

namespace crowd::engine::viewer {

class Presenter {
 public:
  static constexpr std::uint32_t kFramesInFlight = 2;

  Presenter(const Context& context, Window& window, VkPresentModeKHR mode);
  ~Presenter();

  struct Frame {
    VkCommandBuffer cmd = VK_NULL_HANDLE;
    std::uint32_t slot = 0;   // < kFramesInFlight
    std::uint32_t image = 0;  // swapchain image index
  };
  // Waits for the slot's last frame, then acquires an image and begins its command buffer.
  // nullopt while the window is minimised or when the swapchain had to be rebuilt (skip drawing).
  // After it returns, the slot's previous results (the caller's readbacks) are complete.
  std::optional<Frame> begin_frame();
  // Copies `source` (TRANSFER_SRC_OPTIMAL, sRGB colour of the swapchain's extent) to the image.
  void blit(const Frame& frame, VkImage source);
  // The overlay render pass on the image (load, then present layout); draw the HUD in between.
  void begin_overlay_pass(const Frame& frame);
  void end_overlay_pass(const Frame& frame);
  // Submits and presents. With `capture`, the presented pixels are copied out first and
  // captured() returns them once this frame is complete (the call then waits for it).
  void end_frame(const Frame& frame, bool capture = false);
  RgbaImage captured();

  VkExtent2D extent() const { return swapchain_->extent(); }
  VkRenderPass overlay_render_pass() const { return render_pass_.get(); }
  std::uint32_t image_count() const { return swapchain_->image_count(); }
  VkPresentModeKHR present_mode() const { return swapchain_->present_mode(); }
  bool can_capture() const { return swapchain_->can_read_back(); }
  // How many times the swapchain was rebuilt (resizes), for the HUD and tests.
  int rebuilds() const { return rebuilds_; }

 private:
  void rebuild();
  void create_framebuffers();

  const Context& context_;
  Window& window_;
  std::unique_ptr<Swapchain> swapchain_;
  UniqueHandle<VkRenderPass> render_pass_;
  std::vector<UniqueHandle<VkFramebuffer>> framebuffers_;
  std::vector<UniqueHandle<VkSemaphore>> rendered_;  // per swapchain image
  struct Slot {
    std::unique_ptr<CommandRecorder> recorder;
    std::unique_ptr<Fence> fence;  // made signalled: the first wait returns at once
    UniqueHandle<VkSemaphore> acquired;
  };
  std::array<Slot, kFramesInFlight> slots_;
  std::uint32_t next_slot_ = 0;
  bool stale_ = false;  // present said the swapchain no longer fits the window
  VkExtent2D window_extent_{0, 0};  // the window's framebuffer size at the last (re)build
  int rebuilds_ = 0;
  Buffer capture_;
  std::optional<std::uint32_t> capture_slot_;
  VkExtent2D capture_extent_{0, 0};
};

}  // namespace crowd::engine::viewer
