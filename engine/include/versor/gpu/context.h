// The Vulkan instance, the chosen physical device, the logical device and its one queue.
//
// Versor needs Vulkan 1.3 with dynamicRendering, synchronization2 and maintenance4,
// VK_KHR_push_descriptor,
// and a queue family that does graphics and compute. Device choice:
//   * ContextOptions::device, or else the environment variable VERSOR_DEVICE:
//       "lavapipe" / "llvmpipe" / "cpu"  the CPU driver (Mesa lavapipe);
//       "gpu"                            the best non-CPU device;
//       a number                         that index in vkEnumeratePhysicalDevices order;
//       any other text                   the first device whose name contains it;
//   * otherwise the best device: discrete, then integrated, then virtual, then CPU.
// A request that matches no usable device throws versor::Error listing what is available.
#pragma once

#include <vulkan/vulkan.h>

#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include "versor/gpu/memory.h"
#include "versor/gpu/validation.h"

namespace versor::gpu {

class PipelineCache;

struct ContextOptions {
  std::string device;  // empty: VERSOR_DEVICE, then the best device
  // Khronos validation layer and the debug messenger. Also switched on by VERSOR_VALIDATION=1.
  bool validation = false;
  // Synchronization validation on top of the standard checks (only when validation is on).
  // Also switched on by VERSOR_VALIDATION=sync.
  bool synchronization_validation = false;
  std::vector<std::string> instance_extensions;  // e.g. what GLFW needs for a window surface
  std::vector<std::string> device_extensions;    // e.g. VK_KHR_swapchain
  // Where compiled pipelines are kept between runs (PipelineCache); unset: the default
  // (default_pipeline_cache_directory(): $VERSOR_PIPELINE_CACHE, $XDG_CACHE_HOME/versor or
  // ~/.cache/versor); an empty path: in memory only.
  std::optional<std::string> pipeline_cache_directory;
};

// An application's own Vulkan objects, for embedding Versor in a program that already has them.
// Versor records and submits on `queue`, allocates its own memory on `device`, and destroys none
// of these.
struct ExternalDevice {
  VkInstance instance = VK_NULL_HANDLE;
  VkPhysicalDevice physical_device = VK_NULL_HANDLE;
  VkDevice device = VK_NULL_HANDLE;
  VkQueue queue = VK_NULL_HANDLE;
  uint32_t queue_family = 0;
  // Vulkan lets one thread at a time use a queue. Versor submits uploads and frames on `queue`
  // and waits for it to be idle; an application that uses the queue from other threads at the
  // same time gives Versor the mutex it guards the queue with, and Versor holds it for each of
  // its queue calls (never while waiting for a fence). Null: the application does not use the
  // queue while a Versor call runs.
  std::mutex* queue_mutex = nullptr;
  // The device was created with drawIndirectFirstInstance and drawIndirectCount enabled, so that
  // Versor may cull on the GPU (Context::indirect_draws); false: it draws every instance.
  bool indirect_draws = false;
  // As ContextOptions::pipeline_cache_directory.
  std::optional<std::string> pipeline_cache_directory;
};

// Resolved from ContextOptions and the environment (VERSOR_VALIDATION).
struct ValidationSettings {
  bool enabled = false;
  bool synchronization = false;
};
ValidationSettings validation_settings(const ContextOptions& options);

class Context {
 public:
  // Throws versor::Error when no instance or device can be created, naming the reason.
  explicit Context(const ContextOptions& options = {});

  // Adopts an application's device. Preconditions (Versor cannot ask a device what was enabled):
  // the device was created with Vulkan 1.3's dynamicRendering, synchronization2 and maintenance4
  // features and the VK_KHR_push_descriptor extension enabled, and `queue` belongs to
  // `queue_family`. Checked: every handle is set, the physical device supports all of that, and
  // the family does graphics and compute; otherwise throws versor::Error naming what is missing.
  // Validation is the application's business (its instance's layers). On destruction Versor
  // waits for `queue` to be idle and destroys only what it created.
  explicit Context(const ExternalDevice& external);

  ~Context();
  Context(const Context&) = delete;
  Context& operator=(const Context&) = delete;

  VkInstance instance() const { return instance_; }
  VkPhysicalDevice physical_device() const { return physical_device_; }
  VkDevice device() const { return device_; }
  VkQueue queue() const { return queue_; }
  uint32_t queue_family() const { return queue_family_; }
  const VkPhysicalDeviceProperties& properties() const { return properties_; }
  const VkPhysicalDeviceMemoryProperties& memory_properties() const { return memory_properties_; }
  std::string device_name() const { return properties_.deviceName; }
  // Points wider than one pixel (VkPhysicalDeviceFeatures::largePoints): enabled on Versor's own
  // device where the device has it; false on an adopted device (Versor cannot ask what was
  // enabled), whose points are then one pixel wide.
  bool large_points() const { return large_points_; }
  // Indirect draws that culling on the GPU writes: vkCmdDrawIndexedIndirectCount
  // (VkPhysicalDeviceVulkan12Features::drawIndirectCount) with a first instance other than 0
  // (VkPhysicalDeviceFeatures::drawIndirectFirstInstance). Enabled on Versor's own device where
  // the device has both; on an adopted device as ExternalDevice::indirect_draws says.
  bool indirect_draws() const { return indirect_draws_; }
  // "llvmpipe (LLVM 15.0.6, 256 bits), CPU, Vulkan 1.3.230"
  std::string device_description() const;

  bool validation_enabled() const { return messenger_ != VK_NULL_HANDLE; }
  // True for a Context that adopted an application's device.
  bool external() const { return external_; }
  // Messages from the validation layer since creation (empty log when validation is off).
  ValidationLog& validation_log() { return *validation_log_; }
  const ValidationLog& validation_log() const { return *validation_log_; }
  // The same log, kept alive past the Context: what the layer reports while the device and
  // instance are destroyed (objects left alive, for one) can be read after destruction.
  std::shared_ptr<ValidationLog> shared_validation_log() const { return validation_log_; }

  // The queue calls Versor makes, each under the queue lock (ExternalDevice::queue_mutex, or the
  // Context's own), with the fault-injection seam of fault_injection.h. wait_idle waits for all
  // work submitted so far (a fence after it, waited for without the lock). Throw versor::Error
  // (gpu::DeviceLost for a lost device) naming `what`.
  void submit(const VkSubmitInfo2& submit, VkFence fence, const std::string& what);
  void wait_idle(const std::string& what);
  // The lock Versor holds for each of its queue calls.
  std::mutex& queue_mutex() { return *queue_mutex_; }

  // Where buffers and images get their memory.
  MemoryAllocator& allocator() { return *allocator_; }

  // An object shared by everything on this Context under `key`, made by `make` on first use and
  // kept until the Context is destroyed (before its device): for what is costly to make and the
  // same for every user, such as the built-in environment. Thread-safe.
  std::shared_ptr<void> shared_object(const std::string& key,
                                      const std::function<std::shared_ptr<void>()>& make);

  PFN_vkCmdPushDescriptorSetKHR cmd_push_descriptor_set = nullptr;

  // The pipeline cache every pipeline is made with, kept on disk between runs.
  VkPipelineCache pipeline_cache() const;
  const PipelineCache& pipeline_cache_object() const { return *pipeline_cache_; }

 private:
  void release();

  std::shared_ptr<ValidationLog> validation_log_ = std::make_shared<ValidationLog>();
  VkInstance instance_ = VK_NULL_HANDLE;
  VkDebugUtilsMessengerEXT messenger_ = VK_NULL_HANDLE;
  VkPhysicalDevice physical_device_ = VK_NULL_HANDLE;
  VkDevice device_ = VK_NULL_HANDLE;
  VkQueue queue_ = VK_NULL_HANDLE;
  uint32_t queue_family_ = 0;
  VkPhysicalDeviceProperties properties_{};
  VkPhysicalDeviceMemoryProperties memory_properties_{};
  std::unique_ptr<MemoryAllocator> allocator_;
  std::unique_ptr<PipelineCache> pipeline_cache_;
  bool external_ = false;
  bool large_points_ = false;
  bool indirect_draws_ = false;
  std::mutex shared_objects_mutex_;
  std::map<std::string, std::shared_ptr<void>> shared_objects_;
  std::mutex own_queue_mutex_;
  std::mutex* queue_mutex_ = &own_queue_mutex_;
};

}  // namespace versor::gpu
