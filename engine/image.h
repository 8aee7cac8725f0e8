// A 2D device-local image with its memory and one view of the whole image.
#pragma once
#include <cstdint>
#include <string>

#include <vulkan/vulkan.h>

#include "engine/context.h"
#include "engine/unique_handle.h"

namespace crowd::engine {

class Image {
 public:
  Image(const Context& context, VkExtent2D extent, VkFormat format, VkImageUsageFlags usage,
        VkImageAspectFlags aspect, const std::string& debug_name);

  VkImage get() const { return image_.get(); }
  VkImageView view() const { return view_.get(); }
  VkExtent2D extent() const { return extent_; }
  VkFormat format() const { return format_; }
  VkImageAspectFlags aspect() const { return aspect_; }

 private:
  UniqueHandle<VkDeviceMemory> memory_;
  UniqueHandle<VkImage> image_;
  UniqueHandle<VkImageView> view_;
  VkExtent2D extent_;
  VkFormat format_;
  VkImageAspectFlags aspect_;
};

// A 2D view of the whole of `image` (one mip level, one layer).
UniqueHandle<VkImageView> create_image_view(const Context& context, VkImage image, VkFormat format,
                                            VkImageAspectFlags aspect, const std::string& debug_name);

}  // namespace crowd::engine
