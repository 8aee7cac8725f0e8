// The Vulkan instance, the chosen physical device, the logical device and its one queue.
//
// Requires Vulkan 1.3 with dynamicRendering, synchronization2 and maintenance4. Device choice:
// a discrete GPU first, then integrated, virtual, and last a CPU device (lavapipe); within a
// kind, the first one the loader lists. `device_filter` (or CROWD_DEVICE) picks by name instead.
// With validation on, the Khronos layer runs with synchronization validation, and a persistent
// messenger counts every warning and error (validation()).
#pragma once
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include <vulkan/vulkan.h>

#include "engine/unique_handle.h"
#include "engine/validation_messenger.h"

namespace crowd::engine {

struct ContextOptions {
  bool validation = false;                  // Khronos validation layer (+ sync validation)
  bool synchronization_validation = true;   // only with validation
  std::string device_filter;                // substring of the device name; empty: best device
  std::string device_filter_origin = "--device";  // where the filter came from, for messages
  std::string application_name = "VectorCrowd";
  // Where validation messages are counted. Pass one in to read it after the Context is gone:
  // messages about leaked objects arrive while the device is destroyed. Default: a new log.
  std::shared_ptr<ValidationLog> validation_log;
  // Never map device-local memory, so uploads take the staging path of discrete GPUs even on
  // lavapipe (tests use it to validate that path).
  bool force_staging = false;
  // Presentation (the viewer): instance extensions the window system needs (GLFW names them)
  // and VK_KHR_swapchain on the device.
  std::vector<std::string> instance_extensions;
  bool swapchain = false;
};

// Reads CROWD_VALIDATE (1, true or on: validation; 0, false or off: as `options` says; anything
// else: InputError) and CROWD_DEVICE=name from the environment on top of `options`.
ContextOptions options_from_environment(ContextOptions options);

struct DeviceFacts {
  std::string name;
  std::string driver_name;
  std::string driver_info;
  std::uint32_t api_version = 0;
  VkPhysicalDeviceType type = VK_PHYSICAL_DEVICE_TYPE_OTHER;
  bool is_software() const { return type == VK_PHYSICAL_DEVICE_TYPE_CPU; }
};

class Context {
 public:
  explicit Context(const ContextOptions& options = {});
  ~Context();
  Context(const Context&) = delete;
  Context& operator=(const Context&) = delete;

  VkInstance instance() const { return instance_; }
  VkPhysicalDevice physical_device() const { return physical_device_; }
  VkDevice device() const { return device_; }
  VkQueue queue() const { return queue_; }
  std::uint32_t queue_family() const { return queue_family_; }
  const VkPhysicalDeviceProperties& properties() const { return properties_; }
  const VkPhysicalDeviceMemoryProperties& memory_properties() const { return memory_properties_; }
  const DeviceFacts& facts() const { return facts_; }
  bool validation_enabled() const { return validation_enabled_; }
  // Counts of validation messages since the instance was created (zero without validation).
  ValidationLog& validation() { return *validation_log_; }
  const ValidationLog& validation() const { return *validation_log_; }
  bool force_staging() const { return force_staging_; }
  // Mask of the bits a timestamp of this queue carries (timestampValidBits).
  std::uint64_t timestamp_mask() const { return timestamp_mask_; }
  // Nanoseconds per timestamp tick; 0 when the queue has no timestamps.
  double timestamp_period_ns() const { return timestamp_period_ns_; }

  // Gives `handle` a debug name visible in validation messages and capture tools.
  template <typename Handle>
  void name(Handle handle, const std::string& debug_name) const {
    set_name(ObjectTypeOf<Handle>::type, reinterpret_cast<std::uint64_t>(handle), debug_name);
  }

  void wait_idle() const;

 private:
  void create_instance(const ContextOptions& options);
  void pick_physical_device(const ContextOptions& options);
  void create_device(bool swapchain);
  void destroy();
  void set_name(VkObjectType type, std::uint64_t handle, const std::string& debug_name) const;

  std::shared_ptr<ValidationLog> validation_log_;
  VkInstance instance_ = VK_NULL_HANDLE;
  VkDebugUtilsMessengerEXT messenger_ = VK_NULL_HANDLE;
  VkPhysicalDevice physical_device_ = VK_NULL_HANDLE;
  VkDevice device_ = VK_NULL_HANDLE;
  VkQueue queue_ = VK_NULL_HANDLE;
  std::uint32_t queue_family_ = 0;
  VkPhysicalDeviceProperties properties_{};
  VkPhysicalDeviceMemoryProperties memory_properties_{};
  DeviceFacts facts_;
  bool validation_enabled_ = false;
  bool debug_utils_ = false;
  double timestamp_period_ns_ = 0.0;
  std::uint64_t timestamp_mask_ = 0;
  bool force_staging_ = false;
  PFN_vkSetDebugUtilsObjectNameEXT set_object_name_ = nullptr;
};

}  // namespace crowd::engine
