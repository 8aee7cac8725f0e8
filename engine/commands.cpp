#include "engine/commands.h"

#include <limits>

#include "engine/vulkan_error.h"

namespace crowd::engine {

Fence::Fence(const Context& context, bool signaled, const std::string& debug_name) : device_(context.device()) {
  VkFenceCreateInfo info{VK_STRUCTURE_TYPE_FENCE_CREATE_INFO};
  if (signaled) info.flags = VK_FENCE_CREATE_SIGNALED_BIT;
  VkFence fence = VK_NULL_HANDLE;
  CROWD_VK(vkCreateFence(device_, &info, nullptr, &fence));
  fence_ = {device_, fence, vkDestroyFence};
  context.name(fence, debug_name);
}

void Fence::wait_and_reset() const {
  wait();
  reset();
}

void Fence::wait() const {
  VkFence fence = fence_.get();
  CROWD_VK(vkWaitForFences(device_, 1, &fence, VK_TRUE, std::numeric_limits<std::uint64_t>::max()));
}

void Fence::reset() const {
  VkFence fence = fence_.get();
  CROWD_VK(vkResetFences(device_, 1, &fence));
}

CommandRecorder::CommandRecorder(const Context& context, const std::string& debug_name) : context_(context) {
  VkCommandPoolCreateInfo pool_info{VK_STRUCTURE_TYPE_COMMAND_POOL_CREATE_INFO};
  pool_info.flags = VK_COMMAND_POOL_CREATE_RESET_COMMAND_BUFFER_BIT | VK_COMMAND_POOL_CREATE_TRANSIENT_BIT;
  pool_info.queueFamilyIndex = context.queue_family();
  VkCommandPool pool = VK_NULL_HANDLE;
  CROWD_VK(vkCreateCommandPool(context.device(), &pool_info, nullptr, &pool));
  pool_ = {context.device(), pool, vkDestroyCommandPool};
  context.name(pool, debug_name + ".pool");

  VkCommandBufferAllocateInfo info{VK_STRUCTURE_TYPE_COMMAND_BUFFER_ALLOCATE_INFO};
  info.commandPool = pool;
  info.level = VK_COMMAND_BUFFER_LEVEL_PRIMARY;
  info.commandBufferCount = 1;
  CROWD_VK(vkAllocateCommandBuffers(context.device(), &info, &buffer_));
  context.name(buffer_, debug_name);
}

VkCommandBuffer CommandRecorder::begin() {
  CROWD_VK(vkResetCommandBuffer(buffer_, 0));
  VkCommandBufferBeginInfo info{VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO};
  info.flags = VK_COMMAND_BUFFER_USAGE_ONE_TIME_SUBMIT_BIT;
  CROWD_VK(vkBeginCommandBuffer(buffer_, &info));
  return buffer_;
}

void CommandRecorder::submit(VkFence fence, const VkSemaphoreSubmitInfo* wait, const VkSemaphoreSubmitInfo* signal) {
  CROWD_VK(vkEndCommandBuffer(buffer_));
  VkCommandBufferSubmitInfo buffer_info{VK_STRUCTURE_TYPE_COMMAND_BUFFER_SUBMIT_INFO};
  buffer_info.commandBuffer = buffer_;
  VkSubmitInfo2 submit{VK_STRUCTURE_TYPE_SUBMIT_INFO_2};
  submit.commandBufferInfoCount = 1;
  submit.pCommandBufferInfos = &buffer_info;
  submit.waitSemaphoreInfoCount = wait ? 1 : 0;
  submit.pWaitSemaphoreInfos = wait;
  submit.signalSemaphoreInfoCount = signal ? 1 : 0;
  submit.pSignalSemaphoreInfos = signal;
  CROWD_VK(vkQueueSubmit2(context_.queue(), 1, &submit, fence));
}

OneTimeCommands::OneTimeCommands(const Context& context, const std::string& debug_name)
    : recorder_(context, debug_name), fence_(context, false, debug_name + ".fence") {
  recorder_.begin();
}

void OneTimeCommands::submit_and_wait() {
  recorder_.submit(fence_.get());
  fence_.wait_and_reset();
}

}  // namespace crowd::engine
