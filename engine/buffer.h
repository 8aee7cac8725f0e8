// A VkBuffer with its own memory, mapped for its whole life when the memory is host-visible
// (device-local buffers stay unmapped under ContextOptions::force_staging).
#pragma once
#include <cstddef>
#include <span>
#include <string>

#include <vulkan/vulkan.h>

#include "engine/context.h"
#include "engine/memory.h"
#include "engine/unique_handle.h"

namespace crowd::engine {

class Buffer {
 public:
  Buffer() = default;
  Buffer(const Context& context, VkDeviceSize size, VkBufferUsageFlags usage, MemoryUse use,
         const std::string& debug_name);
  Buffer(Buffer&& other) noexcept;
  Buffer& operator=(Buffer&& other) noexcept;

  VkBuffer get() const { return buffer_.get(); }
  VkDeviceSize size() const { return size_; }
  // The buffer's device address; it needs VK_BUFFER_USAGE_SHADER_DEVICE_ADDRESS_BIT.
  VkDeviceAddress address() const { return address_; }
  // Host pointer to the whole buffer, or nullptr when its memory is not host-visible.
  std::byte* mapped() const { return mapped_; }

  // memcpy into a host-visible buffer (coherent memory: no flush needed). Throws if not mapped
  // or out of range.
  void write(std::span<const std::byte> bytes, VkDeviceSize offset = 0);

 private:
  UniqueHandle<VkDeviceMemory> memory_;
  UniqueHandle<VkBuffer> buffer_;
  VkDeviceSize size_ = 0;
  std::byte* mapped_ = nullptr;
  VkDeviceAddress address_ = 0;
};

// Copies `bytes` into `destination`: directly when it is mapped, else through a staging buffer
// and a one-time transfer that this call waits for, made visible to every later command.
// Only for set-up, never per frame.
void upload(const Context& context, Buffer& destination, std::span<const std::byte> bytes);

// Copies out.size() bytes from `source` at `offset` into `out`, through `readback` (grown to fit
// when too small, then kept by the caller so repeated reads do not allocate), after every earlier
// shader write. Waits for the copy.
void download(const Context& context, const Buffer& source, VkDeviceSize offset, std::span<std::byte> out,
              Buffer& readback, const std::string& debug_name);

}  // namespace crowd::engine
