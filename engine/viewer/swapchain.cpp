#include "engine/viewer/swapchain.h"

#include <algorithm>

#include "engine/image.h"
#include "engine/vulkan_error.h"
#include "retarget/scene/input_error.h"

namespace crowd::engine::viewer {
namespace {

struct NamedMode {
  std::string_view name;
  VkPresentModeKHR mode;
};
constexpr NamedMode kModes[] = {{"fifo", VK_PRESENT_MODE_FIFO_KHR},
                                {"mailbox", VK_PRESENT_MODE_MAILBOX_KHR},
                                {"immediate", VK_PRESENT_MODE_IMMEDIATE_KHR},
                                {"fifo-relaxed", VK_PRESENT_MODE_FIFO_RELAXED_KHR}};

}  // namespace

VkPresentModeKHR parse_present_mode(std::string_view name) {
  for (const auto& m : kModes)
    if (m.name == name) return m.mode;
  throw retarget::InputError("--present-mode " + std::string(name) + ": expected fifo, mailbox, immediate or fifo-relaxed");
}

std::string present_mode_name(VkPresentModeKHR mode) {
  for (const auto& m : kModes)
    if (m.mode == mode) return std::string(m.name);
  return "mode " + std::to_string(static_cast<int>(mode));
}

Swapchain::Swapchain(const Context& context, VkSurfaceKHR surface, VkPresentModeKHR mode)
    : context_(context), surface_(surface), mode_(mode) {
  try {
    VkBool32 supported = VK_FALSE;
    CROWD_VK(vkGetPhysicalDeviceSurfaceSupportKHR(context.physical_device(), context.queue_family(), surface, &supported));
    if (!supported) throw NoDeviceError(context.facts().name + " cannot present to this window from its queue");
    std::uint32_t count = 0;
    CROWD_VK(vkGetPhysicalDeviceSurfacePresentModesKHR(context.physical_device(), surface, &count, nullptr));
    std::vector<VkPresentModeKHR> modes(count);
    CROWD_VK(vkGetPhysicalDeviceSurfacePresentModesKHR(context.physical_device(), surface, &count, modes.data()));
    if (std::find(modes.begin(), modes.end(), mode) == modes.end()) {
      std::string names;
      for (VkPresentModeKHR m : modes) names += (names.empty() ? "" : ", ") + present_mode_name(m);
      throw retarget::InputError("--present-mode " + present_mode_name(mode) + ": " + context.facts().name +
                                 " offers only " + names + " for this window");
    }
    CROWD_VK(vkGetPhysicalDeviceSurfaceFormatsKHR(context.physical_device(), surface, &count, nullptr));
    std::vector<VkSurfaceFormatKHR> formats(count);
    CROWD_VK(vkGetPhysicalDeviceSurfaceFormatsKHR(context.physical_device(), surface, &count, formats.data()));
    // sRGB encoding by the hardware, like the offscreen target: its blit then keeps colours.
    for (VkFormat wanted : {VK_FORMAT_B8G8R8A8_SRGB, VK_FORMAT_R8G8B8A8_SRGB}) {
      for (const auto& f : formats)
        if (f.format == wanted && f.colorSpace == VK_COLOR_SPACE_SRGB_NONLINEAR_KHR) {
          format_ = f.format;
          color_space_ = f.colorSpace;
        }
      if (format_ != VK_FORMAT_UNDEFINED) break;
    }
    if (format_ == VK_FORMAT_UNDEFINED) throw NoDeviceError("the window offers no 8-bit sRGB swapchain format");
  } catch (...) {
    vkDestroySurfaceKHR(context.instance(), surface_, nullptr);
    throw;
  }
}

Swapchain::~Swapchain() {
  context_.wait_idle();
  views_.clear();
  if (swapchain_) vkDestroySwapchainKHR(context_.device(), swapchain_, nullptr);
  vkDestroySurfaceKHR(context_.instance(), surface_, nullptr);
}

bool Swapchain::recreate(VkExtent2D wanted) {
  context_.wait_idle();
  VkSurfaceCapabilitiesKHR caps;
  CROWD_VK(vkGetPhysicalDeviceSurfaceCapabilitiesKHR(context_.physical_device(), surface_, &caps));
  VkExtent2D extent;
  if (caps.currentExtent.width != 0xFFFFFFFFu) {
    extent = caps.currentExtent;
  } else {
    extent.width = std::clamp(wanted.width, caps.minImageExtent.width, caps.maxImageExtent.width);
    extent.height = std::clamp(wanted.height, caps.minImageExtent.height, caps.maxImageExtent.height);
  }
  if (extent.width == 0 || extent.height == 0) return false;  // minimised since the caller looked
  extent_ = extent;
  read_back_ = (caps.supportedUsageFlags & VK_IMAGE_USAGE_TRANSFER_SRC_BIT) != 0;
  std::uint32_t images = std::max(caps.minImageCount + 1, 3u);
  if (caps.maxImageCount > 0) images = std::min(images, caps.maxImageCount);

  VkSwapchainCreateInfoKHR info{VK_STRUCTURE_TYPE_SWAPCHAIN_CREATE_INFO_KHR};
  info.surface = surface_;
  info.minImageCount = images;
  info.imageFormat = format_;
  info.imageColorSpace = color_space_;
  info.imageExtent = extent_;
  info.imageArrayLayers = 1;
  info.imageUsage = VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | VK_IMAGE_USAGE_TRANSFER_DST_BIT |
                    (caps.supportedUsageFlags & VK_IMAGE_USAGE_TRANSFER_SRC_BIT);
  info.imageSharingMode = VK_SHARING_MODE_EXCLUSIVE;
  info.preTransform = caps.currentTransform;
  info.compositeAlpha = VK_COMPOSITE_ALPHA_OPAQUE_BIT_KHR;
  info.presentMode = mode_;
  info.clipped = VK_TRUE;
  info.oldSwapchain = swapchain_;
  VkSwapchainKHR created = VK_NULL_HANDLE;
  CROWD_VK(vkCreateSwapchainKHR(context_.device(), &info, nullptr, &created));
  views_.clear();
  if (swapchain_) vkDestroySwapchainKHR(context_.device(), swapchain_, nullptr);
  swapchain_ = created;
  context_.name(swapchain_, "viewer.swapchain");

  std::uint32_t count = 0;
  CROWD_VK(vkGetSwapchainImagesKHR(context_.device(), swapchain_, &count, nullptr));
  images_.resize(count);
  CROWD_VK(vkGetSwapchainImagesKHR(context_.device(), swapchain_, &count, images_.data()));
  for (std::uint32_t i = 0; i < count; ++i)
    views_.push_back(create_image_view(context_, images_[i], format_, VK_IMAGE_ASPECT_COLOR_BIT,
                                       "viewer.swapchain.view." + std::to_string(i)));
  return true;
}

bool Swapchain::acquire(VkSemaphore signal, std::uint32_t& index) {
  const VkResult result = vkAcquireNextImageKHR(context_.device(), swapchain_, UINT64_MAX, signal, VK_NULL_HANDLE, &index);
  if (result == VK_ERROR_OUT_OF_DATE_KHR) return false;
  if (result != VK_SUBOPTIMAL_KHR) CROWD_VK(result);
  return true;
}

bool Swapchain::present(VkSemaphore wait, std::uint32_t index) {
  VkPresentInfoKHR info{VK_STRUCTURE_TYPE_PRESENT_INFO_KHR};
  info.waitSemaphoreCount = 1;
  info.pWaitSemaphores = &wait;
  info.swapchainCount = 1;
  info.pSwapchains = &swapchain_;
  info.pImageIndices = &index;
  const VkResult result = vkQueuePresentKHR(context_.queue(), &info);
  if (result == VK_ERROR_OUT_OF_DATE_KHR || result == VK_SUBOPTIMAL_KHR) return false;
  CROWD_VK(result);
  return true;
}

}  // namespace crowd::engine::viewer
