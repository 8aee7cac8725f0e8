// The window's surface and swapchain: sRGB 8-bit format, the chosen present mode, images usable
// as colour attachments, blit destinations and copy sources (screenshots read back what is
// presented). Recreated on resize; acquire and present report an out-of-date swapchain.
#pragma once
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include <vulkan/vulkan.h>

#include "engine/context.h"
#include "engine/unique_handle.h"

namespace crowd::engine::viewer {

// "fifo" (vsync, always available), "mailbox", "immediate", "fifo-relaxed"; InputError otherwise.
VkPresentModeKHR parse_present_mode(std::string_view name);
std::string present_mode_name(VkPresentModeKHR mode);

class Swapchain {
 public:
  // Takes ownership of `surface`. Throws InputError when the device cannot present `mode` to it
  // (naming the modes it can), NoDeviceError when its queue cannot present at all.
  Swapchain(const Context& context, VkSurfaceKHR surface, VkPresentModeKHR mode);
  ~Swapchain();
  Swapchain(const Swapchain&) = delete;
  Swapchain& operator=(const Swapchain&) = delete;

  // Waits for the device, then builds the swapchain for `extent` (clamped to what the surface
  // allows). False, keeping the old one, when the surface is 0 × 0 (minimised).
  bool recreate(VkExtent2D extent);

  VkFormat format() const { return format_; }
  VkExtent2D extent() const { return extent_; }
  VkPresentModeKHR present_mode() const { return mode_; }
  std::uint32_t image_count() const { return static_cast<std::uint32_t>(images_.size()); }
  VkImage image(std::uint32_t i) const { return images_[i]; }
  VkImageView view(std::uint32_t i) const { return views_[i].get(); }
  // Whether the images allow copies out of them (screenshots).
  bool can_read_back() const { return read_back_; }
  // The image bytes are B, G, R, A (else R, G, B, A).
  bool bgra() const { return format_ == VK_FORMAT_B8G8R8A8_SRGB || format_ == VK_FORMAT_B8G8R8A8_UNORM; }

  // False when the swapchain is out of date (recreate it and skip the frame).
  bool acquire(VkSemaphore signal, std::uint32_t& index);
  // False when it is out of date or suboptimal (recreate it before the next frame).
  bool present(VkSemaphore wait, std::uint32_t index);

 private:
  const Context& context_;
  VkSurfaceKHR surface_;
  VkSwapchainKHR swapchain_ = VK_NULL_HANDLE;
  VkFormat format_ = VK_FORMAT_UNDEFINED;
  VkColorSpaceKHR color_space_ = VK_COLOR_SPACE_SRGB_NONLINEAR_KHR;
  VkPresentModeKHR mode_;
  VkExtent2D extent_{0, 0};
  bool read_back_ = false;
  std::vector<VkImage> images_;
  std::vector<UniqueHandle<VkImageView>> views_;
};

}  // namespace crowd::engine::viewer
