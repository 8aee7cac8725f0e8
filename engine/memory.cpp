#include "engine/memory.h"

#include <utility>

#include "engine/vulkan_error.h"

namespace crowd::engine {

namespace {
// Preferred flag sets per use, best first. Why several: lavapipe has a single type that is all
// of these at once, while discrete GPUs split device-local from host-visible.
struct Preference {
  VkMemoryPropertyFlags required;
  VkMemoryPropertyFlags preferred;
  VkMemoryPropertyFlags avoided = 0;  // a type with these is taken only when nothing else fits
};

Preference preference(MemoryUse use) {
  switch (use) {
    case MemoryUse::DeviceLocal:
      return {VK_MEMORY_PROPERTY_DEVICE_LOCAL_BIT, VK_MEMORY_PROPERTY_DEVICE_LOCAL_BIT};
    case MemoryUse::Upload:
      return {VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT | VK_MEMORY_PROPERTY_HOST_COHERENT_BIT,
              VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT | VK_MEMORY_PROPERTY_HOST_COHERENT_BIT |
                  VK_MEMORY_PROPERTY_DEVICE_LOCAL_BIT};
    case MemoryUse::Readback:
      return {VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT | VK_MEMORY_PROPERTY_HOST_COHERENT_BIT,
              VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT | VK_MEMORY_PROPERTY_HOST_COHERENT_BIT |
                  VK_MEMORY_PROPERTY_HOST_CACHED_BIT};
    case MemoryUse::Staging:
      return {VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT | VK_MEMORY_PROPERTY_HOST_COHERENT_BIT,
              VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT | VK_MEMORY_PROPERTY_HOST_COHERENT_BIT,
              VK_MEMORY_PROPERTY_DEVICE_LOCAL_BIT};
  }
  return {0, 0};
}

bool fits(const VkMemoryPropertyFlags flags, VkMemoryPropertyFlags wanted, VkMemoryPropertyFlags avoided) {
  return (flags & wanted) == wanted && (flags & avoided) == 0;
}
}  // namespace

UniqueHandle<VkDeviceMemory> allocate_memory(const Context& context, const VkMemoryRequirements& requirements,
                                             MemoryUse use, VkMemoryPropertyFlags* chosen_flags) {
  const auto& types = context.memory_properties();
  const Preference want = preference(use);
  int chosen = -1;
  // Best first: preferred flags without avoided ones, required without avoided, then required.
  const std::pair<VkMemoryPropertyFlags, VkMemoryPropertyFlags> passes[] = {
      {want.preferred, want.avoided}, {want.required, want.avoided}, {want.required, 0}};
  for (const auto& [wanted, avoided] : passes) {
    for (std::uint32_t i = 0; i < types.memoryTypeCount && chosen < 0; ++i) {
      if ((requirements.memoryTypeBits & (1u << i)) && fits(types.memoryTypes[i].propertyFlags, wanted, avoided))
        chosen = static_cast<int>(i);
    }
    if (chosen >= 0) break;
  }
  if (chosen < 0) throw VulkanError("allocate_memory (no suitable memory type)", VK_ERROR_FEATURE_NOT_PRESENT);
  if (chosen_flags) *chosen_flags = types.memoryTypes[chosen].propertyFlags;

  // Every allocation may back a buffer read by device address (the crowd's per-character
  // arrays); the flag costs nothing for the others.
  VkMemoryAllocateFlagsInfo flags{VK_STRUCTURE_TYPE_MEMORY_ALLOCATE_FLAGS_INFO};
  flags.flags = VK_MEMORY_ALLOCATE_DEVICE_ADDRESS_BIT;
  VkMemoryAllocateInfo info{VK_STRUCTURE_TYPE_MEMORY_ALLOCATE_INFO, &flags};
  info.allocationSize = requirements.size;
  info.memoryTypeIndex = static_cast<std::uint32_t>(chosen);
  VkDeviceMemory memory = VK_NULL_HANDLE;
  CROWD_VK(vkAllocateMemory(context.device(), &info, nullptr, &memory));
  return {context.device(), memory, vkFreeMemory};
}

}  // namespace crowd::engine
