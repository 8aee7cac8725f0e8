// Pipelines from the embedded SPIR-V (shaders/shader_library.h): descriptor set layouts,
// pipeline layouts, compute pipelines and dynamic-rendering graphics pipelines.
#pragma once
#include <cstdint>
#include <span>
#include <string>
#include <utility>
#include <vector>

#include <vulkan/vulkan.h>

#include "engine/context.h"
#include "engine/unique_handle.h"

namespace crowd::engine {

UniqueHandle<VkShaderModule> create_shader_module(const Context& context, const std::string& shader_name);

UniqueHandle<VkDescriptorSetLayout> create_descriptor_set_layout(
    const Context& context, std::span<const VkDescriptorSetLayoutBinding> bindings, const std::string& debug_name);

UniqueHandle<VkPipelineLayout> create_pipeline_layout(const Context& context,
                                                      std::span<const VkDescriptorSetLayout> set_layouts,
                                                      std::uint32_t push_constant_bytes,
                                                      const std::string& debug_name);

// `specialization` (optional) sets the shader's constant_id constants.
UniqueHandle<VkPipeline> create_compute_pipeline(const Context& context, const std::string& shader_name,
                                                 VkPipelineLayout layout, const std::string& debug_name,
                                                 const VkSpecializationInfo* specialization = nullptr);

// A descriptor set of one layout, in a pool of its own, its bindings written once.
struct BufferBinding {
  std::uint32_t binding;
  VkDescriptorType type;  // a uniform or storage buffer
  VkBuffer buffer;        // the whole buffer is bound
};
class OwnedDescriptorSet {
 public:
  OwnedDescriptorSet() = default;
  OwnedDescriptorSet(UniqueHandle<VkDescriptorPool> pool, VkDescriptorSet set) : pool_(std::move(pool)), set_(set) {}
  // Frees the set before its pool goes: Mesa 22.3's lavapipe leaks the debug name of a set that
  // is released by destroying its pool (found by LeakSanitizer).
  ~OwnedDescriptorSet() { reset(); }
  OwnedDescriptorSet(OwnedDescriptorSet&& other) noexcept
      : pool_(std::move(other.pool_)), set_(std::exchange(other.set_, VK_NULL_HANDLE)) {}
  OwnedDescriptorSet& operator=(OwnedDescriptorSet&& other) noexcept {
    if (this != &other) {
      reset();
      pool_ = std::move(other.pool_);
      set_ = std::exchange(other.set_, VK_NULL_HANDLE);
    }
    return *this;
  }
  VkDescriptorSet get() const { return set_; }

 private:
  void reset();
  UniqueHandle<VkDescriptorPool> pool_;
  VkDescriptorSet set_ = VK_NULL_HANDLE;
};

// A descriptor pool for `max_sets` sets of `sizes`, named `debug_name`. Sets may be freed one by
// one (FREE_DESCRIPTOR_SET), which every owner here does before the pool goes.
UniqueHandle<VkDescriptorPool> create_descriptor_pool(const Context& context, std::span<const VkDescriptorPoolSize> sizes,
                                                      std::uint32_t max_sets, const std::string& debug_name);

OwnedDescriptorSet create_descriptor_set(const Context& context, VkDescriptorSetLayout layout,
                                         std::span<const BufferBinding> bindings, const std::string& debug_name);

struct GraphicsPipelineDesc {
  std::string vertex_shader;   // embedded shader names
  std::string fragment_shader;
  VkPipelineLayout layout = VK_NULL_HANDLE;
  VkFormat color_format = VK_FORMAT_UNDEFINED;
  VkFormat depth_format = VK_FORMAT_UNDEFINED;
  VkPrimitiveTopology topology = VK_PRIMITIVE_TOPOLOGY_TRIANGLE_LIST;
  VkCullModeFlags cull_mode = VK_CULL_MODE_NONE;
  bool depth_test = true;
  bool depth_write = true;
  bool alpha_blend = false;  // source-over blending by the fragment's alpha (ground shadows)
};

// No vertex input: every shader here pulls its data from storage buffers by gl_VertexIndex.
// Viewport and scissor are dynamic.
UniqueHandle<VkPipeline> create_graphics_pipeline(const Context& context, const GraphicsPipelineDesc& desc,
                                                  const std::string& debug_name);

}  // namespace crowd::engine
