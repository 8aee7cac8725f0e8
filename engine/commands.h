// Command pools, command buffers, fences and submission.
#pragma once
#include <cstdint>
#include <string>

#include <vulkan/vulkan.h>

#include "engine/context.h"
#include "engine/unique_handle.h"

namespace crowd::engine {

class Fence {
 public:
  Fence(const Context& context, bool signaled, const std::string& debug_name);
  VkFence get() const { return fence_.get(); }
  // Waits (without a time limit: lavapipe frames of large crowds take seconds) and resets.
  void wait_and_reset() const;
  // The two halves, for a frame loop that must not reset before it knows it will submit.
  void wait() const;
  void reset() const;

 private:
  VkDevice device_;
  UniqueHandle<VkFence> fence_;
};

// A resettable pool with one primary command buffer: what a frame loop or a set-up step records.
class CommandRecorder {
 public:
  CommandRecorder(const Context& context, const std::string& debug_name);
  VkCommandBuffer get() const { return buffer_; }
  // Resets the buffer and begins recording (one-time submit).
  VkCommandBuffer begin();
  // Ends recording and submits to the context's queue, signalling `fence`; optionally waiting for
  // and signalling a semaphore (a swapchain image's acquire and present).
  void submit(VkFence fence, const VkSemaphoreSubmitInfo* wait = nullptr, const VkSemaphoreSubmitInfo* signal = nullptr);

 private:
  const Context& context_;
  UniqueHandle<VkCommandPool> pool_;
  VkCommandBuffer buffer_ = VK_NULL_HANDLE;  // freed with the pool
};

// Record-submit-wait for set-up work (uploads, clears).
class OneTimeCommands {
 public:
  OneTimeCommands(const Context& context, const std::string& debug_name);
  VkCommandBuffer get() const { return recorder_.get(); }
  void submit_and_wait();

 private:
  CommandRecorder recorder_;
  Fence fence_;
};

}  // namespace crowd::engine
