#include "engine/context.h"

#include <algorithm>
#include <cstdlib>
#include <cstring>
#include <optional>
#include <string>
#include <vector>

#include "engine/vulkan_error.h"
#include "retarget/scene/input_error.h"

namespace crowd::engine {

namespace {

constexpr const char* kValidationLayer = "VK_LAYER_KHRONOS_validation";
constexpr const char* kNoDeviceHint =
    "install Mesa's software Vulkan driver (Debian: apt-get install mesa-vulkan-drivers) or a GPU driver; "
    "`vulkaninfo --summary` (package vulkan-tools) lists what the loader sees";

bool has_layer(const char* name) {
  std::uint32_t count = 0;
  vkEnumerateInstanceLayerProperties(&count, nullptr);
  std::vector<VkLayerProperties> layers(count);
  vkEnumerateInstanceLayerProperties(&count, layers.data());
  return std::any_of(layers.begin(), layers.end(), [&](const auto& l) { return std::strcmp(l.layerName, name) == 0; });
}

bool lists_extension(const std::vector<VkExtensionProperties>& extensions, const char* name) {
  return std::any_of(extensions.begin(), extensions.end(),
                     [&](const auto& e) { return std::strcmp(e.extensionName, name) == 0; });
}

bool has_instance_extension(const char* name) {
  std::uint32_t count = 0;
  vkEnumerateInstanceExtensionProperties(nullptr, &count, nullptr);
  std::vector<VkExtensionProperties> extensions(count);
  vkEnumerateInstanceExtensionProperties(nullptr, &count, extensions.data());
  return lists_extension(extensions, name);
}

int type_rank(VkPhysicalDeviceType type) {
  switch (type) {
    case VK_PHYSICAL_DEVICE_TYPE_DISCRETE_GPU: return 4;
    case VK_PHYSICAL_DEVICE_TYPE_INTEGRATED_GPU: return 3;
    case VK_PHYSICAL_DEVICE_TYPE_VIRTUAL_GPU: return 2;
    case VK_PHYSICAL_DEVICE_TYPE_CPU: return 1;
    default: return 0;
  }
}

bool has_device_extension(VkPhysicalDevice device, const char* name) {
  std::uint32_t count = 0;
  vkEnumerateDeviceExtensionProperties(device, nullptr, &count, nullptr);
  std::vector<VkExtensionProperties> extensions(count);
  vkEnumerateDeviceExtensionProperties(device, nullptr, &count, extensions.data());
  return lists_extension(extensions, name);
}

// Why a device is unusable, or nullopt when it has everything we need.
std::optional<std::string> unsuitable(VkPhysicalDevice device, std::uint32_t* queue_family, bool swapchain) {
  if (swapchain && !has_device_extension(device, VK_KHR_SWAPCHAIN_EXTENSION_NAME))
    return std::string("cannot present to a window (no VK_KHR_swapchain)");
  VkPhysicalDeviceProperties properties;
  vkGetPhysicalDeviceProperties(device, &properties);
  if (properties.apiVersion < VK_API_VERSION_1_3) return "supports only Vulkan " +
      std::to_string(VK_API_VERSION_MAJOR(properties.apiVersion)) + "." +
      std::to_string(VK_API_VERSION_MINOR(properties.apiVersion)) + ", 1.3 is required";
  VkPhysicalDeviceVulkan13Features features13{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_VULKAN_1_3_FEATURES};
  VkPhysicalDeviceVulkan12Features features12{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_VULKAN_1_2_FEATURES, &features13};
  VkPhysicalDeviceFeatures2 features{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_FEATURES_2, &features12};
  vkGetPhysicalDeviceFeatures2(device, &features);
  if (!features13.dynamicRendering || !features13.synchronization2 || !features13.maintenance4)
    return std::string("lacks dynamicRendering, synchronization2 or maintenance4");
  // The per-character arrays are reached by device address (shaders/shared/gpu_types.h).
  if (!features12.bufferDeviceAddress) return std::string("lacks bufferDeviceAddress");
  std::uint32_t count = 0;
  vkGetPhysicalDeviceQueueFamilyProperties(device, &count, nullptr);
  std::vector<VkQueueFamilyProperties> families(count);
  vkGetPhysicalDeviceQueueFamilyProperties(device, &count, families.data());
  constexpr VkQueueFlags kNeeded = VK_QUEUE_GRAPHICS_BIT | VK_QUEUE_COMPUTE_BIT;
  for (std::uint32_t i = 0; i < count; ++i) {
    if ((families[i].queueFlags & kNeeded) == kNeeded) {
      *queue_family = i;
      return std::nullopt;
    }
  }
  return std::string("has no queue with both graphics and compute");
}

}  // namespace

ContextOptions options_from_environment(ContextOptions options) {
  // A switch reads as one: "false" or "off" must not turn validation on, and a typo is said.
  if (const char* value = std::getenv("CROWD_VALIDATE"); value && *value) {
    const std::string text(value);
    if (text == "1" || text == "true" || text == "on") {
      options.validation = true;
    } else if (text != "0" && text != "false" && text != "off") {
      // The command line prints messages with control characters escaped (tools/error_text.h).
      throw retarget::InputError("CROWD_VALIDATE=" + text.substr(0, 32) + ": expected 0, 1, false, true, off or on");
    }
  }
  if (const char* value = std::getenv("CROWD_DEVICE"); value && *value && options.device_filter.empty()) {
    options.device_filter = value;
    options.device_filter_origin = "CROWD_DEVICE";
  }
  return options;
}

Context::Context(const ContextOptions& options)
    : validation_log_(options.validation_log ? options.validation_log : std::make_shared<ValidationLog>()),
      force_staging_(options.force_staging) {
  try {
    create_instance(options);
    pick_physical_device(options);
    create_device(options.swapchain);
  } catch (...) {
    destroy();  // the destructor does not run for a constructor that throws
    throw;
  }
}

Context::~Context() { destroy(); }

void Context::destroy() {
  if (device_) vkDestroyDevice(std::exchange(device_, VK_NULL_HANDLE), nullptr);
  if (messenger_) {
    auto destroy = reinterpret_cast<PFN_vkDestroyDebugUtilsMessengerEXT>(
        vkGetInstanceProcAddr(instance_, "vkDestroyDebugUtilsMessengerEXT"));
    destroy(instance_, std::exchange(messenger_, VK_NULL_HANDLE), nullptr);
  }
  if (instance_) vkDestroyInstance(std::exchange(instance_, VK_NULL_HANDLE), nullptr);
}

void Context::create_instance(const ContextOptions& options) {
  std::vector<const char*> layers;
  std::vector<const char*> extensions;
  validation_enabled_ = options.validation;
  if (validation_enabled_) {
    if (!has_layer(kValidationLayer))
      throw NoDeviceError(std::string("validation was requested but ") + kValidationLayer +
                          " is not installed (Debian: apt-get install vulkan-validationlayers)");
    layers.push_back(kValidationLayer);
  }
  debug_utils_ = has_instance_extension(VK_EXT_DEBUG_UTILS_EXTENSION_NAME);
  if (debug_utils_) extensions.push_back(VK_EXT_DEBUG_UTILS_EXTENSION_NAME);
  for (const std::string& name : options.instance_extensions) {
    if (!has_instance_extension(name.c_str()))
      throw NoDeviceError("the Vulkan instance lacks " + name + ", which the window system needs");
    extensions.push_back(name.c_str());
  }

  VkApplicationInfo app{VK_STRUCTURE_TYPE_APPLICATION_INFO};
  app.pApplicationName = options.application_name.c_str();
  app.pEngineName = "VectorCrowd";
  app.apiVersion = VK_API_VERSION_1_3;

  VkDebugUtilsMessengerCreateInfoEXT messenger_info = validation_log_->create_info();
  const VkValidationFeatureEnableEXT sync_validation = VK_VALIDATION_FEATURE_ENABLE_SYNCHRONIZATION_VALIDATION_EXT;
  VkValidationFeaturesEXT features{VK_STRUCTURE_TYPE_VALIDATION_FEATURES_EXT};
  features.enabledValidationFeatureCount = 1;
  features.pEnabledValidationFeatures = &sync_validation;

  VkInstanceCreateInfo info{VK_STRUCTURE_TYPE_INSTANCE_CREATE_INFO};
  info.pApplicationInfo = &app;
  info.enabledLayerCount = static_cast<std::uint32_t>(layers.size());
  info.ppEnabledLayerNames = layers.data();
  info.enabledExtensionCount = static_cast<std::uint32_t>(extensions.size());
  info.ppEnabledExtensionNames = extensions.data();
  if (validation_enabled_ && debug_utils_) {
    info.pNext = &messenger_info;
    if (options.synchronization_validation) messenger_info.pNext = &features;
  }

  const VkResult result = vkCreateInstance(&info, nullptr, &instance_);
  if (result == VK_ERROR_INCOMPATIBLE_DRIVER || result == VK_ERROR_INITIALIZATION_FAILED)
    throw NoDeviceError(std::string("no Vulkan 1.3 driver could be loaded (") + to_string(result) + "): " +
                        kNoDeviceHint);
  check(result, "vkCreateInstance");

  if (validation_enabled_ && debug_utils_) {
    messenger_info.pNext = nullptr;
    auto create = reinterpret_cast<PFN_vkCreateDebugUtilsMessengerEXT>(
        vkGetInstanceProcAddr(instance_, "vkCreateDebugUtilsMessengerEXT"));
    CROWD_VK(create(instance_, &messenger_info, nullptr, &messenger_));
  }
  if (debug_utils_)
    set_object_name_ = reinterpret_cast<PFN_vkSetDebugUtilsObjectNameEXT>(
        vkGetInstanceProcAddr(instance_, "vkSetDebugUtilsObjectNameEXT"));
}

void Context::pick_physical_device(const ContextOptions& options) {
  std::uint32_t count = 0;
  CROWD_VK(vkEnumeratePhysicalDevices(instance_, &count, nullptr));
  std::vector<VkPhysicalDevice> devices(count);
  CROWD_VK(vkEnumeratePhysicalDevices(instance_, &count, devices.data()));

  std::string rejected;
  int best_rank = -1;
  for (VkPhysicalDevice device : devices) {
    VkPhysicalDeviceProperties properties;
    vkGetPhysicalDeviceProperties(device, &properties);
    if (!options.device_filter.empty() &&
        std::string(properties.deviceName).find(options.device_filter) == std::string::npos) {
      rejected += std::string("; ") + properties.deviceName + ": name does not contain '" + options.device_filter + "'";
      continue;
    }
    std::uint32_t family = 0;
    if (auto why = unsuitable(device, &family, options.swapchain)) {
      rejected += std::string("; ") + properties.deviceName + ": " + *why;
      continue;
    }
    if (type_rank(properties.deviceType) > best_rank) {
      best_rank = type_rank(properties.deviceType);
      physical_device_ = device;
      queue_family_ = family;
    }
  }
  if (!physical_device_) {
    // A filter the user gave is what they will want to check first: name it as they wrote it.
    const std::string where = options.device_filter.empty() ? ""
                              : options.device_filter_origin == "CROWD_DEVICE"
                                  ? "CROWD_DEVICE=" + options.device_filter + ": "
                                  : options.device_filter_origin + " " + options.device_filter + ": ";
    throw NoDeviceError(where + "no usable Vulkan 1.3 device (" + std::to_string(count) + " found" + rejected + "): " +
                        kNoDeviceHint);
  }

  VkPhysicalDeviceDriverProperties driver{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_DRIVER_PROPERTIES};
  VkPhysicalDeviceProperties2 properties2{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_PROPERTIES_2, &driver};
  vkGetPhysicalDeviceProperties2(physical_device_, &properties2);
  properties_ = properties2.properties;
  vkGetPhysicalDeviceMemoryProperties(physical_device_, &memory_properties_);
  facts_.name = properties_.deviceName;
  facts_.driver_name = driver.driverName;
  facts_.driver_info = driver.driverInfo;
  facts_.api_version = properties_.apiVersion;
  facts_.type = properties_.deviceType;

  std::uint32_t family_count = 0;
  vkGetPhysicalDeviceQueueFamilyProperties(physical_device_, &family_count, nullptr);
  std::vector<VkQueueFamilyProperties> families(family_count);
  vkGetPhysicalDeviceQueueFamilyProperties(physical_device_, &family_count, families.data());
  const std::uint32_t valid_bits = families[queue_family_].timestampValidBits;
  if (valid_bits > 0) {
    timestamp_period_ns_ = properties_.limits.timestampPeriod;
    timestamp_mask_ = valid_bits >= 64 ? ~std::uint64_t{0} : (std::uint64_t{1} << valid_bits) - 1;
  }
}

void Context::create_device(bool swapchain) {
  const float priority = 1.0f;
  VkDeviceQueueCreateInfo queue_info{VK_STRUCTURE_TYPE_DEVICE_QUEUE_CREATE_INFO};
  queue_info.queueFamilyIndex = queue_family_;
  queue_info.queueCount = 1;
  queue_info.pQueuePriorities = &priority;

  VkPhysicalDeviceVulkan13Features features13{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_VULKAN_1_3_FEATURES};
  features13.dynamicRendering = VK_TRUE;
  features13.synchronization2 = VK_TRUE;
  features13.maintenance4 = VK_TRUE;
  VkPhysicalDeviceVulkan12Features features12{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_VULKAN_1_2_FEATURES, &features13};
  features12.bufferDeviceAddress = VK_TRUE;
  VkPhysicalDeviceFeatures2 features{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_FEATURES_2, &features12};

  VkDeviceCreateInfo info{VK_STRUCTURE_TYPE_DEVICE_CREATE_INFO, &features};
  info.queueCreateInfoCount = 1;
  info.pQueueCreateInfos = &queue_info;
  const char* swapchain_extension = VK_KHR_SWAPCHAIN_EXTENSION_NAME;
  if (swapchain) {
    info.enabledExtensionCount = 1;
    info.ppEnabledExtensionNames = &swapchain_extension;
  }
  CROWD_VK(vkCreateDevice(physical_device_, &info, nullptr, &device_));
  vkGetDeviceQueue(device_, queue_family_, 0, &queue_);
  name(queue_, "crowd.queue");
}

void Context::set_name(VkObjectType type, std::uint64_t handle, const std::string& debug_name) const {
  if (!set_object_name_ || handle == 0) return;
  VkDebugUtilsObjectNameInfoEXT info{VK_STRUCTURE_TYPE_DEBUG_UTILS_OBJECT_NAME_INFO_EXT};
  info.objectType = type;
  info.objectHandle = handle;
  info.pObjectName = debug_name.c_str();
  set_object_name_(device_, &info);
}

void Context::wait_idle() const { CROWD_VK(vkDeviceWaitIdle(device_)); }

}  // namespace crowd::engine
