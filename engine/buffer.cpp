#include "engine/buffer.h"

#include <cstring>
#include <stdexcept>
#include <utility>

#include "engine/barriers.h"
#include "engine/commands.h"
#include "engine/vulkan_error.h"

namespace crowd::engine {

Buffer::Buffer(const Context& context, VkDeviceSize size, VkBufferUsageFlags usage, MemoryUse use,
               const std::string& debug_name)
    : size_(size) {
  if (use == MemoryUse::DeviceLocal) usage |= VK_BUFFER_USAGE_TRANSFER_DST_BIT;
  VkBufferCreateInfo info{VK_STRUCTURE_TYPE_BUFFER_CREATE_INFO};
  info.size = size;
  info.usage = usage;
  info.sharingMode = VK_SHARING_MODE_EXCLUSIVE;
  VkBuffer buffer = VK_NULL_HANDLE;
  CROWD_VK(vkCreateBuffer(context.device(), &info, nullptr, &buffer));
  buffer_ = {context.device(), buffer, vkDestroyBuffer};
  context.name(buffer, debug_name);

  VkMemoryRequirements requirements;
  vkGetBufferMemoryRequirements(context.device(), buffer, &requirements);
  VkMemoryPropertyFlags flags = 0;
  memory_ = allocate_memory(context, requirements, use, &flags);
  context.name(memory_.get(), debug_name + ".memory");
  CROWD_VK(vkBindBufferMemory(context.device(), buffer, memory_.get(), 0));
  if (usage & VK_BUFFER_USAGE_SHADER_DEVICE_ADDRESS_BIT) {
    VkBufferDeviceAddressInfo address{VK_STRUCTURE_TYPE_BUFFER_DEVICE_ADDRESS_INFO};
    address.buffer = buffer;
    address_ = vkGetBufferDeviceAddress(context.device(), &address);
  }
  const bool mappable = (flags & VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT) && (flags & VK_MEMORY_PROPERTY_HOST_COHERENT_BIT);
  if (mappable && !(use == MemoryUse::DeviceLocal && context.force_staging())) {
    void* pointer = nullptr;
    CROWD_VK(vkMapMemory(context.device(), memory_.get(), 0, VK_WHOLE_SIZE, 0, &pointer));
    mapped_ = static_cast<std::byte*>(pointer);
  }
}

Buffer::Buffer(Buffer&& other) noexcept
    : memory_(std::move(other.memory_)),
      buffer_(std::move(other.buffer_)),
      size_(std::exchange(other.size_, 0)),
      mapped_(std::exchange(other.mapped_, nullptr)),
      address_(std::exchange(other.address_, 0)) {}

Buffer& Buffer::operator=(Buffer&& other) noexcept {
  if (this != &other) {
    buffer_ = std::move(other.buffer_);
    memory_ = std::move(other.memory_);
    size_ = std::exchange(other.size_, 0);
    mapped_ = std::exchange(other.mapped_, nullptr);
    address_ = std::exchange(other.address_, 0);
  }
  return *this;
}

void Buffer::write(std::span<const std::byte> bytes, VkDeviceSize offset) {
  if (!mapped_) throw std::logic_error("Buffer::write on a buffer that is not host-visible");
  if (offset + bytes.size() > size_) throw std::out_of_range("Buffer::write past the end of the buffer");
  std::memcpy(mapped_ + offset, bytes.data(), bytes.size());
}

void upload(const Context& context, Buffer& destination, std::span<const std::byte> bytes) {
  if (destination.mapped()) {
    destination.write(bytes);
    return;
  }
  Buffer staging(context, bytes.size(), VK_BUFFER_USAGE_TRANSFER_SRC_BIT, MemoryUse::Staging, "crowd.staging");
  staging.write(bytes);
  OneTimeCommands commands(context, "crowd.upload");
  VkBufferCopy region{0, 0, bytes.size()};
  vkCmdCopyBuffer(commands.get(), staging.get(), destination.get(), 1, &region);
  // A fence makes the copy complete, not visible: later submissions read these bytes as
  // vertex indices, storage, uniforms or indirect arguments.
  memory_barrier(commands.get(), {VK_PIPELINE_STAGE_2_COPY_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT},
                 {VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT, VK_ACCESS_2_MEMORY_READ_BIT});
  commands.submit_and_wait();
}

void download(const Context& context, const Buffer& source, VkDeviceSize offset, std::span<std::byte> out,
              Buffer& readback, const std::string& debug_name) {
  if (out.empty()) return;
  if (readback.size() < out.size())
    readback = Buffer(context, out.size(), VK_BUFFER_USAGE_TRANSFER_DST_BIT, MemoryUse::Readback, debug_name);
  OneTimeCommands commands(context, debug_name);
  memory_barrier(commands.get(), {VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT, VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT},
                 {VK_PIPELINE_STAGE_2_COPY_BIT, VK_ACCESS_2_TRANSFER_READ_BIT});
  const VkBufferCopy region{offset, 0, out.size()};
  vkCmdCopyBuffer(commands.get(), source.get(), readback.get(), 1, &region);
  copies_to_host_barrier(commands.get());
  commands.submit_and_wait();
  std::memcpy(out.data(), readback.mapped(), out.size());
}

}  // namespace crowd::engine
