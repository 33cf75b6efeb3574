// Device memory: one VkDeviceMemory per buffer or image.
//
// Versor's resources are few and long-lived (meshes, targets, a handful of frame buffers), so a
// dedicated allocation each is simple and wastes nothing. The allocator is honest about it: it
// counts live allocations and bytes, and refuses with a clear error before passing the device's
// maxMemoryAllocationCount. Mapped memory is always HOST_COHERENT, so no flushes are needed.
#pragma once

#include <vulkan/vulkan.h>

#include <string>

namespace versor::gpu {

enum class MemoryUsage {
  device_local,  // GPU-only data; mapped as well when the device-local type is host-visible (UMA)
  upload,        // written by the CPU, read by the GPU (staging, per-frame data)
  readback,      // written by the GPU, read by the CPU (prefers HOST_CACHED)
};

struct Allocation {
  VkDeviceMemory memory = VK_NULL_HANDLE;
  VkDeviceSize size = 0;
  uint32_t type_index = 0;
  void* mapped = nullptr;  // non-null when the memory is host-visible
};

struct MemoryStats {
  size_t live_allocations = 0;
  VkDeviceSize live_bytes = 0;
  size_t peak_allocations = 0;
  VkDeviceSize peak_bytes = 0;
};

class MemoryAllocator {
 public:
  MemoryAllocator(VkDevice device, const VkPhysicalDeviceMemoryProperties& properties,
                  uint32_t max_allocations);
  MemoryAllocator(const MemoryAllocator&) = delete;
  MemoryAllocator& operator=(const MemoryAllocator&) = delete;

  // Allocates (and maps, where host-visible) memory for `what` (used in error messages).
  // Throws versor::Error when no memory type fits or the device refuses.
  Allocation allocate(const VkMemoryRequirements& requirements, MemoryUsage usage,
                      const std::string& what);
  // Frees an allocation made by this allocator; a default-constructed one is ignored.
  void free(Allocation& allocation);

  MemoryStats stats() const { return stats_; }

 private:
  VkDevice device_;
  VkPhysicalDeviceMemoryProperties properties_;
  uint32_t max_allocations_;
  MemoryStats stats_;
};

// The memory of one buffer or image: an allocation owned, freed by its allocator when the owner
// goes or is moved over. Move-only; moving leaves the source empty.
class DeviceMemory {
 public:
  DeviceMemory() = default;
  // Allocates for `requirements` (MemoryAllocator::allocate: throws versor::Error naming `what`).
  // `allocator` must outlive this object.
  DeviceMemory(MemoryAllocator& allocator, const VkMemoryRequirements& requirements,
               MemoryUsage usage, const std::string& what);
  // The memory of `buffer` (or `image`), made on `device`: allocated for its requirements and
  // bound to it. Throws versor::Error naming `what` when allocation or binding fails.
  static DeviceMemory bound_to(MemoryAllocator& allocator, VkDevice device, VkBuffer buffer,
                               MemoryUsage usage, const std::string& what);
  static DeviceMemory bound_to(MemoryAllocator& allocator, VkDevice device, VkImage image,
                               MemoryUsage usage, const std::string& what);
  ~DeviceMemory();
  DeviceMemory(DeviceMemory&& other) noexcept;
  DeviceMemory& operator=(DeviceMemory&& other) noexcept;
  DeviceMemory(const DeviceMemory&) = delete;
  DeviceMemory& operator=(const DeviceMemory&) = delete;

  VkDeviceMemory handle() const { return allocation_.memory; }
  // Non-null when the memory is host-visible.
  void* mapped() const { return allocation_.mapped; }

 private:
  void release();

  MemoryAllocator* allocator_ = nullptr;
  Allocation allocation_;
};

}  // namespace versor::gpu
