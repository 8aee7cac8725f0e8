// One owner per Vulkan object: a move-only handle that destroys what it holds.
#pragma once
#include <utility>

#include <vulkan/vulkan.h>

namespace crowd::engine {

// Owns a device-level object destroyed by `void destroy(VkDevice, Handle, const VkAllocationCallbacks*)`,
// the signature of every vkDestroy* and of vkFreeMemory.
template <typename Handle>
class UniqueHandle {
 public:
  using Destroy = void (*)(VkDevice, Handle, const VkAllocationCallbacks*);

  UniqueHandle() = default;
  UniqueHandle(VkDevice device, Handle handle, Destroy destroy)
      : device_(device), handle_(handle), destroy_(destroy) {}
  ~UniqueHandle() { reset(); }

  UniqueHandle(UniqueHandle&& other) noexcept
      : device_(other.device_), handle_(std::exchange(other.handle_, VK_NULL_HANDLE)), destroy_(other.destroy_) {}
  UniqueHandle& operator=(UniqueHandle&& other) noexcept {
    if (this != &other) {
      reset();
      device_ = other.device_;
      handle_ = std::exchange(other.handle_, VK_NULL_HANDLE);
      destroy_ = other.destroy_;
    }
    return *this;
  }
  UniqueHandle(const UniqueHandle&) = delete;
  UniqueHandle& operator=(const UniqueHandle&) = delete;

  Handle get() const { return handle_; }
  VkDevice device() const { return device_; }
  explicit operator bool() const { return handle_ != VK_NULL_HANDLE; }

  void reset() {
    if (handle_ != VK_NULL_HANDLE) destroy_(device_, std::exchange(handle_, VK_NULL_HANDLE), nullptr);
  }

 private:
  VkDevice device_ = VK_NULL_HANDLE;
  Handle handle_ = VK_NULL_HANDLE;
  Destroy destroy_ = nullptr;
};

// The VkObjectType of a handle type, for debug names.
template <typename Handle> struct ObjectTypeOf;
#define CROWD_OBJECT_TYPE(Handle, value) \
  template <> struct ObjectTypeOf<Handle> { static constexpr VkObjectType type = value; };
CROWD_OBJECT_TYPE(VkBuffer, VK_OBJECT_TYPE_BUFFER)
CROWD_OBJECT_TYPE(VkImage, VK_OBJECT_TYPE_IMAGE)
CROWD_OBJECT_TYPE(VkImageView, VK_OBJECT_TYPE_IMAGE_VIEW)
CROWD_OBJECT_TYPE(VkDeviceMemory, VK_OBJECT_TYPE_DEVICE_MEMORY)
CROWD_OBJECT_TYPE(VkShaderModule, VK_OBJECT_TYPE_SHADER_MODULE)
CROWD_OBJECT_TYPE(VkPipeline, VK_OBJECT_TYPE_PIPELINE)
CROWD_OBJECT_TYPE(VkPipelineLayout, VK_OBJECT_TYPE_PIPELINE_LAYOUT)
CROWD_OBJECT_TYPE(VkDescriptorSetLayout, VK_OBJECT_TYPE_DESCRIPTOR_SET_LAYOUT)
CROWD_OBJECT_TYPE(VkDescriptorPool, VK_OBJECT_TYPE_DESCRIPTOR_POOL)
CROWD_OBJECT_TYPE(VkDescriptorSet, VK_OBJECT_TYPE_DESCRIPTOR_SET)
CROWD_OBJECT_TYPE(VkCommandPool, VK_OBJECT_TYPE_COMMAND_POOL)
CROWD_OBJECT_TYPE(VkCommandBuffer, VK_OBJECT_TYPE_COMMAND_BUFFER)
CROWD_OBJECT_TYPE(VkFence, VK_OBJECT_TYPE_FENCE)
CROWD_OBJECT_TYPE(VkSemaphore, VK_OBJECT_TYPE_SEMAPHORE)
CROWD_OBJECT_TYPE(VkQueryPool, VK_OBJECT_TYPE_QUERY_POOL)
CROWD_OBJECT_TYPE(VkQueue, VK_OBJECT_TYPE_QUEUE)
CROWD_OBJECT_TYPE(VkSwapchainKHR, VK_OBJECT_TYPE_SWAPCHAIN_KHR)
CROWD_OBJECT_TYPE(VkRenderPass, VK_OBJECT_TYPE_RENDER_PASS)
CROWD_OBJECT_TYPE(VkFramebuffer, VK_OBJECT_TYPE_FRAMEBUFFER)
CROWD_OBJECT_TYPE(VkSampler, VK_OBJECT_TYPE_SAMPLER)
#undef CROWD_OBJECT_TYPE

}  // namespace crowd::engine
