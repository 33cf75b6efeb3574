#include "versor/gpu/context.h"
#include "versor/gpu/pipeline_cache.h"

#include "versor/gpu/fault_injection.h"

#include <algorithm>
#include <cctype>
#include <cstdlib>
#include <cstring>
#include <optional>

#include "versor/error.h"
#include "versor/gpu/vk_check.h"

namespace versor::gpu {

namespace {

constexpr const char* kValidationLayer = "VK_LAYER_KHRONOS_validation";

std::string lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return std::tolower(c); });
  return s;
}

const char* device_type_name(VkPhysicalDeviceType type) {
  switch (type) {
    case VK_PHYSICAL_DEVICE_TYPE_DISCRETE_GPU:
      return "discrete GPU";
    case VK_PHYSICAL_DEVICE_TYPE_INTEGRATED_GPU:
      return "integrated GPU";
    case VK_PHYSICAL_DEVICE_TYPE_VIRTUAL_GPU:
      return "virtual GPU";
    case VK_PHYSICAL_DEVICE_TYPE_CPU:
      return "CPU";
    default:
      return "other";
  }
}

int type_rank(VkPhysicalDeviceType type) {
  switch (type) {
    case VK_PHYSICAL_DEVICE_TYPE_DISCRETE_GPU:
      return 4;
    case VK_PHYSICAL_DEVICE_TYPE_INTEGRATED_GPU:
      return 3;
    case VK_PHYSICAL_DEVICE_TYPE_VIRTUAL_GPU:
      return 2;
    case VK_PHYSICAL_DEVICE_TYPE_CPU:
      return 1;
    default:
      return 0;
  }
}

bool has_layer(const char* name) {
  uint32_t count = 0;
  vkEnumerateInstanceLayerProperties(&count, nullptr);
  std::vector<VkLayerProperties> layers(count);
  vkEnumerateInstanceLayerProperties(&count, layers.data());
  return std::any_of(layers.begin(), layers.end(), [&](const VkLayerProperties& l) {
    return std::strcmp(l.layerName, name) == 0;
  });
}

struct Candidate {
  VkPhysicalDevice device;
  VkPhysicalDeviceProperties properties;
  std::optional<uint32_t> queue_family;
  std::string unusable_reason;  // empty when usable
};

Candidate inspect(VkPhysicalDevice device, const std::vector<std::string>& extensions) {
  Candidate c{device, {}, std::nullopt, {}};
  vkGetPhysicalDeviceProperties(device, &c.properties);
  if (c.properties.apiVersion < VK_API_VERSION_1_3) {
    c.unusable_reason =
        "supports only Vulkan " + std::to_string(VK_API_VERSION_MAJOR(c.properties.apiVersion)) +
        "." + std::to_string(VK_API_VERSION_MINOR(c.properties.apiVersion)) + ", Versor needs 1.3";
    return c;
  }
  VkPhysicalDeviceVulkan13Features features13{
      VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_VULKAN_1_3_FEATURES};
  VkPhysicalDeviceFeatures2 features{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_FEATURES_2, &features13};
  vkGetPhysicalDeviceFeatures2(device, &features);
  if (!features13.dynamicRendering || !features13.synchronization2 || !features13.maintenance4) {
    c.unusable_reason = "lacks dynamicRendering, synchronization2 or maintenance4";
    return c;
  }
  uint32_t count = 0;
  vkEnumerateDeviceExtensionProperties(device, nullptr, &count, nullptr);
  std::vector<VkExtensionProperties> available(count);
  vkEnumerateDeviceExtensionProperties(device, nullptr, &count, available.data());
  for (const std::string& wanted : extensions) {
    const bool found = std::any_of(available.begin(), available.end(),
                                   [&](const auto& e) { return wanted == e.extensionName; });
    if (!found) {
      c.unusable_reason = "lacks the extension " + wanted;
      return c;
    }
  }
  vkGetPhysicalDeviceQueueFamilyProperties(device, &count, nullptr);
  std::vector<VkQueueFamilyProperties> families(count);
  vkGetPhysicalDeviceQueueFamilyProperties(device, &count, families.data());
  const VkQueueFlags needed = VK_QUEUE_GRAPHICS_BIT | VK_QUEUE_COMPUTE_BIT;
  for (uint32_t i = 0; i < count; ++i) {
    if ((families[i].queueFlags & needed) == needed) {
      c.queue_family = i;
      break;
    }
  }
  if (!c.queue_family) c.unusable_reason = "has no queue family with graphics and compute";
  return c;
}

bool matches(const Candidate& c, size_t index, const std::string& request) {
  const std::string name = lower(c.properties.deviceName);
  if (request == "lavapipe" || request == "llvmpipe" || request == "cpu") {
    return c.properties.deviceType == VK_PHYSICAL_DEVICE_TYPE_CPU ||
           name.find("llvmpipe") != std::string::npos;
  }
  if (request == "gpu") return c.properties.deviceType != VK_PHYSICAL_DEVICE_TYPE_CPU;
  if (!request.empty() && std::all_of(request.begin(), request.end(), ::isdigit)) {
    return std::to_string(index) == request;
  }
  return name.find(request) != std::string::npos;
}

std::string describe(const std::vector<Candidate>& candidates) {
  std::string text;
  for (size_t i = 0; i < candidates.size(); ++i) {
    const Candidate& c = candidates[i];
    text += "\n  [" + std::to_string(i) + "] " + c.properties.deviceName + " (" +
            device_type_name(c.properties.deviceType) + ")" +
            (c.unusable_reason.empty() ? "" : ": unusable, " + c.unusable_reason);
  }
  return candidates.empty() ? "\n  (no Vulkan devices; is mesa-vulkan-drivers installed?)" : text;
}

std::vector<const char*> c_strings(const std::vector<std::string>& strings) {
  std::vector<const char*> result;
  for (const std::string& s : strings) result.push_back(s.c_str());
  return result;
}

}  // namespace

ValidationSettings validation_settings(const ContextOptions& options) {
  ValidationSettings settings{options.validation, options.synchronization_validation};
  if (const char* env = std::getenv("VERSOR_VALIDATION")) {
    const std::string value = lower(env);
    if (value == "1" || value == "on" || value == "true") settings.enabled = true;
    if (value == "sync") settings.enabled = settings.synchronization = true;
  }
  settings.synchronization = settings.synchronization && settings.enabled;
  return settings;
}

Context::Context(const ContextOptions& options) {
  const ValidationSettings validation = validation_settings(options);
  if (validation.enabled && !has_layer(kValidationLayer)) {
    throw Error(std::string("validation was requested but the layer ") + kValidationLayer +
                " is not installed (Debian package: vulkan-validationlayers)");
  }

  std::vector<std::string> instance_extensions = options.instance_extensions;
  if (validation.enabled) instance_extensions.push_back(VK_EXT_DEBUG_UTILS_EXTENSION_NAME);
  const std::vector<const char*> instance_extension_names = c_strings(instance_extensions);

  VkApplicationInfo app{VK_STRUCTURE_TYPE_APPLICATION_INFO};
  app.pApplicationName = "Versor";
  app.pEngineName = "Versor";
  app.apiVersion = VK_API_VERSION_1_3;

  VkDebugUtilsMessengerCreateInfoEXT messenger_info{
      VK_STRUCTURE_TYPE_DEBUG_UTILS_MESSENGER_CREATE_INFO_EXT};
  messenger_info.messageSeverity = VK_DEBUG_UTILS_MESSAGE_SEVERITY_WARNING_BIT_EXT |
                                   VK_DEBUG_UTILS_MESSAGE_SEVERITY_ERROR_BIT_EXT;
  messenger_info.messageType = VK_DEBUG_UTILS_MESSAGE_TYPE_GENERAL_BIT_EXT |
                               VK_DEBUG_UTILS_MESSAGE_TYPE_VALIDATION_BIT_EXT |
                               VK_DEBUG_UTILS_MESSAGE_TYPE_PERFORMANCE_BIT_EXT;
  messenger_info.pfnUserCallback = validation_callback;
  messenger_info.pUserData = validation_log_.get();

  const VkValidationFeatureEnableEXT sync_feature =
      VK_VALIDATION_FEATURE_ENABLE_SYNCHRONIZATION_VALIDATION_EXT;
  VkValidationFeaturesEXT features{VK_STRUCTURE_TYPE_VALIDATION_FEATURES_EXT};
  features.enabledValidationFeatureCount = 1;
  features.pEnabledValidationFeatures = &sync_feature;
  if (validation.synchronization) messenger_info.pNext = &features;

  VkInstanceCreateInfo instance_info{VK_STRUCTURE_TYPE_INSTANCE_CREATE_INFO};
  instance_info.pApplicationInfo = &app;
  instance_info.enabledExtensionCount = static_cast<uint32_t>(instance_extension_names.size());
  instance_info.ppEnabledExtensionNames = instance_extension_names.data();
  if (validation.enabled) {
    instance_info.enabledLayerCount = 1;
    instance_info.ppEnabledLayerNames = &kValidationLayer;
    instance_info.pNext = &messenger_info;  // also reports problems inside vkCreateInstance
  }
  VK_CHECK(vkCreateInstance(&instance_info, nullptr, &instance_), "creating the Vulkan instance");

  try {
    if (validation.enabled) {
      messenger_info.pNext = nullptr;
      auto create_messenger = reinterpret_cast<PFN_vkCreateDebugUtilsMessengerEXT>(
          vkGetInstanceProcAddr(instance_, "vkCreateDebugUtilsMessengerEXT"));
      if (!create_messenger) throw Error("the validation layer offers no debug messenger");
      VK_CHECK(create_messenger(instance_, &messenger_info, nullptr, &messenger_),
               "creating the validation debug messenger");
    }

    uint32_t count = 0;
    VK_CHECK(vkEnumeratePhysicalDevices(instance_, &count, nullptr), "listing Vulkan devices");
    std::vector<VkPhysicalDevice> devices(count);
    VK_CHECK(vkEnumeratePhysicalDevices(instance_, &count, devices.data()),
             "listing Vulkan devices");

    std::vector<std::string> device_extensions = options.device_extensions;
    device_extensions.push_back(VK_KHR_PUSH_DESCRIPTOR_EXTENSION_NAME);
    std::vector<Candidate> candidates;
    for (VkPhysicalDevice d : devices) candidates.push_back(inspect(d, device_extensions));

    std::string request = options.device;
    if (request.empty()) {
      if (const char* env = std::getenv("VERSOR_DEVICE")) request = env;
    }
    request = lower(request);
    const Candidate* chosen = nullptr;
    for (size_t i = 0; i < candidates.size(); ++i) {
      const Candidate& c = candidates[i];
      if (!c.unusable_reason.empty()) continue;
      if (!request.empty()) {
        if (matches(c, i, request)) {
          chosen = &c;
          break;
        }
      } else if (!chosen ||
                 type_rank(c.properties.deviceType) > type_rank(chosen->properties.deviceType)) {
        chosen = &c;
      }
    }
    if (!chosen) {
      throw Error(request.empty()
                      ? "no usable Vulkan device found; devices:" + describe(candidates)
                      : "no usable Vulkan device matches '" + request +
                            "' (from --device or VERSOR_DEVICE); devices:" + describe(candidates));
    }
    physical_device_ = chosen->device;
    properties_ = chosen->properties;
    queue_family_ = *chosen->queue_family;
    vkGetPhysicalDeviceMemoryProperties(physical_device_, &memory_properties_);

    const float priority = 1.0f;
    VkDeviceQueueCreateInfo queue_info{VK_STRUCTURE_TYPE_DEVICE_QUEUE_CREATE_INFO};
    queue_info.queueFamilyIndex = queue_family_;
    queue_info.queueCount = 1;
    queue_info.pQueuePriorities = &priority;

    VkPhysicalDeviceVulkan12Features supported12{
        VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_VULKAN_1_2_FEATURES};
    VkPhysicalDeviceFeatures2 supported2{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_FEATURES_2,
                                         &supported12};
    vkGetPhysicalDeviceFeatures2(physical_device_, &supported2);
    VkPhysicalDeviceVulkan12Features features12{
        VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_VULKAN_1_2_FEATURES};
    VkPhysicalDeviceVulkan13Features features13{
        VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_VULKAN_1_3_FEATURES, &features12};
    features13.dynamicRendering = VK_TRUE;
    features13.synchronization2 = VK_TRUE;
    features13.maintenance4 = VK_TRUE;  // SPIR-V 1.6 compute shaders declare LocalSizeId
    VkPhysicalDeviceFeatures2 device_features{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_FEATURES_2,
                                              &features13};
    VkPhysicalDeviceFeatures supported{};
    vkGetPhysicalDeviceFeatures(physical_device_, &supported);
    large_points_ = supported.largePoints == VK_TRUE;  // optional: glTF POINTS are drawn wider
    device_features.features.largePoints = supported.largePoints;
    // Optional: culling on the GPU draws what it keeps through indirect commands.
    indirect_draws_ =
        supported.drawIndirectFirstInstance == VK_TRUE && supported12.drawIndirectCount == VK_TRUE;
    device_features.features.drawIndirectFirstInstance = indirect_draws_ ? VK_TRUE : VK_FALSE;
    features12.drawIndirectCount = indirect_draws_ ? VK_TRUE : VK_FALSE;

    const std::vector<const char*> device_extension_names = c_strings(device_extensions);
    VkDeviceCreateInfo device_info{VK_STRUCTURE_TYPE_DEVICE_CREATE_INFO, &device_features};
    device_info.queueCreateInfoCount = 1;
    device_info.pQueueCreateInfos = &queue_info;
    device_info.enabledExtensionCount = static_cast<uint32_t>(device_extension_names.size());
    device_info.ppEnabledExtensionNames = device_extension_names.data();
    VK_CHECK(vkCreateDevice(physical_device_, &device_info, nullptr, &device_),
             "creating the logical device on " + device_name());
    vkGetDeviceQueue(device_, queue_family_, 0, &queue_);
    allocator_ = std::make_unique<MemoryAllocator>(device_, memory_properties_,
                                                   properties_.limits.maxMemoryAllocationCount);
    cmd_push_descriptor_set = reinterpret_cast<PFN_vkCmdPushDescriptorSetKHR>(
        vkGetDeviceProcAddr(device_, "vkCmdPushDescriptorSetKHR"));
    if (!cmd_push_descriptor_set)
      throw Error("vkCmdPushDescriptorSetKHR is missing on " + device_name());
    pipeline_cache_ = std::make_unique<PipelineCache>(
        device_, properties_,
        options.pipeline_cache_directory ? std::filesystem::path(*options.pipeline_cache_directory)
                                         : default_pipeline_cache_directory());
  } catch (...) {
    release();  // the destructor does not run for a constructor that throws
    throw;
  }
}

Context::Context(const ExternalDevice& external) : external_(true) {
  if (!external.instance || !external.physical_device || !external.device || !external.queue)
    throw Error(
        "adopting an application's device: every handle (instance, physical device, "
        "device, queue) must be set");
  const Candidate c = inspect(external.physical_device, {VK_KHR_PUSH_DESCRIPTOR_EXTENSION_NAME});
  if (!c.unusable_reason.empty())
    throw Error(std::string("the application's device ") + c.properties.deviceName + " " +
                c.unusable_reason);
  uint32_t count = 0;
  vkGetPhysicalDeviceQueueFamilyProperties(external.physical_device, &count, nullptr);
  std::vector<VkQueueFamilyProperties> families(count);
  vkGetPhysicalDeviceQueueFamilyProperties(external.physical_device, &count, families.data());
  const VkQueueFlags needed = VK_QUEUE_GRAPHICS_BIT | VK_QUEUE_COMPUTE_BIT;
  if (external.queue_family >= count ||
      (families[external.queue_family].queueFlags & needed) != needed)
    throw Error("the application's queue family " + std::to_string(external.queue_family) +
                " does not do graphics and compute");
  instance_ = external.instance;
  physical_device_ = external.physical_device;
  device_ = external.device;
  queue_ = external.queue;
  queue_family_ = external.queue_family;
  if (external.queue_mutex) queue_mutex_ = external.queue_mutex;
  indirect_draws_ = external.indirect_draws;
  properties_ = c.properties;
  vkGetPhysicalDeviceMemoryProperties(physical_device_, &memory_properties_);
  allocator_ = std::make_unique<MemoryAllocator>(device_, memory_properties_,
                                                 properties_.limits.maxMemoryAllocationCount);
  cmd_push_descriptor_set = reinterpret_cast<PFN_vkCmdPushDescriptorSetKHR>(
      vkGetDeviceProcAddr(device_, "vkCmdPushDescriptorSetKHR"));
  if (!cmd_push_descriptor_set) {
    allocator_.reset();
    throw Error(
        "vkCmdPushDescriptorSetKHR is missing: the application's device was created "
        "without VK_KHR_push_descriptor");
  }
  pipeline_cache_ = std::make_unique<PipelineCache>(
      device_, properties_,
      external.pipeline_cache_directory ? std::filesystem::path(*external.pipeline_cache_directory)
                                        : default_pipeline_cache_directory());
}

VkPipelineCache Context::pipeline_cache() const {
  return pipeline_cache_->handle();
}

Context::~Context() {
  release();
}

std::shared_ptr<void> Context::shared_object(const std::string& key,
                                             const std::function<std::shared_ptr<void>()>& make) {
  const std::lock_guard lock(shared_objects_mutex_);
  std::shared_ptr<void>& object = shared_objects_[key];
  if (!object) object = make();  // on failure the slot stays empty, to be made again
  return object;
}

void Context::release() {
  if (external_) {
    // The application's objects: wait for Versor's work, destroy nothing of theirs.
    if (queue_) {
      std::lock_guard lock(*queue_mutex_);
      vkQueueWaitIdle(queue_);
    }
    shared_objects_.clear();
    pipeline_cache_.reset();
    allocator_.reset();
    return;
  }
  if (device_) vkDeviceWaitIdle(device_);
  shared_objects_.clear();
  pipeline_cache_.reset();  // written to disk while the device is still there
  allocator_.reset();
  if (device_) {
    vkDeviceWaitIdle(device_);
    vkDestroyDevice(device_, nullptr);
    device_ = VK_NULL_HANDLE;
  }
  if (messenger_) {
    auto destroy_messenger = reinterpret_cast<PFN_vkDestroyDebugUtilsMessengerEXT>(
        vkGetInstanceProcAddr(instance_, "vkDestroyDebugUtilsMessengerEXT"));
    destroy_messenger(instance_, messenger_, nullptr);
    messenger_ = VK_NULL_HANDLE;
  }
  if (instance_) {
    vkDestroyInstance(instance_, nullptr);
    instance_ = VK_NULL_HANDLE;
  }
}

void Context::submit(const VkSubmitInfo2& submit, VkFence fence, const std::string& what) {
  VkResult result = take_injected_fault(FaultSite::submission);
  if (result == VK_SUCCESS) {
    std::lock_guard lock(*queue_mutex_);
    result = vkQueueSubmit2(queue_, 1, &submit, fence);
  }
  VK_CHECK(result, "submitting " + what);
}

void Context::wait_idle(const std::string& what) {
  // A fence after everything submitted so far, waited for without the queue lock: other threads
  // may go on submitting while the GPU drains.
  VkFenceCreateInfo fence_info{VK_STRUCTURE_TYPE_FENCE_CREATE_INFO};
  VkFence fence = VK_NULL_HANDLE;
  VK_CHECK(vkCreateFence(device_, &fence_info, nullptr, &fence), "creating a fence for " + what);
  struct Destroy {
    VkDevice device;
    VkFence fence;
    ~Destroy() { vkDestroyFence(device, fence, nullptr); }
  } destroy{device_, fence};
  VkSubmitInfo2 empty{VK_STRUCTURE_TYPE_SUBMIT_INFO_2};
  submit(empty, fence, "a wait for the GPU to finish " + what);
  VK_CHECK(vkWaitForFences(device_, 1, &fence, VK_TRUE, UINT64_MAX),
           "waiting for the GPU to finish " + what);
}

std::string Context::device_description() const {
  return std::string(properties_.deviceName) + ", " + device_type_name(properties_.deviceType) +
         ", Vulkan " + std::to_string(VK_API_VERSION_MAJOR(properties_.apiVersion)) + "." +
         std::to_string(VK_API_VERSION_MINOR(properties_.apiVersion)) + "." +
         std::to_string(VK_API_VERSION_PATCH(properties_.apiVersion));
}

}  // namespace versor::gpu
