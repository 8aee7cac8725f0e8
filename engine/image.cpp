#include "engine/image.h"

#include "engine/memory.h"
#include "engine/vulkan_error.h"

namespace crowd::engine {

Image::Image(const Context& context, VkExtent2D extent, VkFormat format, VkImageUsageFlags usage,
             VkImageAspectFlags aspect, const std::string& debug_name)
    : extent_(extent), format_(format), aspect_(aspect) {
  VkImageCreateInfo info{VK_STRUCTURE_TYPE_IMAGE_CREATE_INFO};
  info.imageType = VK_IMAGE_TYPE_2D;
  info.format = format;
  info.extent = {extent.width, extent.height, 1};
  info.mipLevels = 1;
  info.arrayLayers = 1;
  info.samples = VK_SAMPLE_COUNT_1_BIT;
  info.tiling = VK_IMAGE_TILING_OPTIMAL;
  info.usage = usage;
  info.initialLayout = VK_IMAGE_LAYOUT_UNDEFINED;
  VkImage image = VK_NULL_HANDLE;
  CROWD_VK(vkCreateImage(context.device(), &info, nullptr, &image));
  image_ = {context.device(), image, vkDestroyImage};
  context.name(image, debug_name);

  VkMemoryRequirements requirements;
  vkGetImageMemoryRequirements(context.device(), image, &requirements);
  memory_ = allocate_memory(context, requirements, MemoryUse::DeviceLocal, nullptr);
  context.name(memory_.get(), debug_name + ".memory");
  CROWD_VK(vkBindImageMemory(context.device(), image, memory_.get(), 0));

  view_ = create_image_view(context, image, format, aspect, debug_name + ".view");
}

UniqueHandle<VkImageView> create_image_view(const Context& context, VkImage image, VkFormat format,
                                            VkImageAspectFlags aspect, const std::string& debug_name) {
  VkImageViewCreateInfo view_info{VK_STRUCTURE_TYPE_IMAGE_VIEW_CREATE_INFO};
  view_info.image = image;
  view_info.viewType = VK_IMAGE_VIEW_TYPE_2D;
  view_info.format = format;
  view_info.subresourceRange = {aspect, 0, 1, 0, 1};
  VkImageView view = VK_NULL_HANDLE;
  CROWD_VK(vkCreateImageView(context.device(), &view_info, nullptr, &view));
  context.name(view, debug_name);
  return {context.device(), view, vkDestroyImageView};
}

}  // namespace crowd::engine
