#include "versor/gpu/memory.h"

#include <algorithm>
#include <utility>

#include "versor/error.h"
#include "versor/gpu/fault_injection.h"
#include "versor/gpu/vk_check.h"

namespace versor::gpu {

namespace {

struct TypeChoice {
  VkMemoryPropertyFlags required;
  VkMemoryPropertyFlags preferred;
};

TypeChoice choice_for(MemoryUsage usage) {
  const VkMemoryPropertyFlags host =
      VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT | VK_MEMORY_PROPERTY_HOST_COHERENT_BIT;
  switch (usage) {
    case MemoryUsage::device_local:
      return {VK_MEMORY_PROPERTY_DEVICE_LOCAL_BIT, 0};
    case MemoryUsage::upload:
      return {host, VK_MEMORY_PROPERTY_DEVICE_LOCAL_BIT};
    case MemoryUsage::readback:
      return {host, VK_MEMORY_PROPERTY_HOST_CACHED_BIT};
  }
  return {0, 0};
}

}  // namespace

MemoryAllocator::MemoryAllocator(VkDevice device,
                                 const VkPhysicalDeviceMemoryProperties& properties,
                                 uint32_t max_allocations)
    : device_(device), properties_(properties), max_allocations_(max_allocations) {}

Allocation MemoryAllocator::allocate(const VkMemoryRequirements& requirements, MemoryUsage usage,
                                     const std::string& what) {
  const TypeChoice choice = choice_for(usage);
  int best = -1;
  for (uint32_t i = 0; i < properties_.memoryTypeCount; ++i) {
    const VkMemoryPropertyFlags flags = properties_.memoryTypes[i].propertyFlags;
    if ((requirements.memoryTypeBits & (1u << i)) == 0) continue;
    if ((flags & choice.required) != choice.required) continue;
    if (best < 0 ||
        ((flags & choice.preferred) == choice.preferred &&
         (properties_.memoryTypes[best].propertyFlags & choice.preferred) != choice.preferred)) {
      best = static_cast<int>(i);
    }
  }
  if (best < 0) throw Error("no suitable memory type for " + what);
  if (stats_.live_allocations + 1 > max_allocations_) {
    throw Error("too many device memory allocations (device limit " +
                std::to_string(max_allocations_) + ") while allocating " + what);
  }

  Allocation allocation;
  allocation.size = requirements.size;
  allocation.type_index = static_cast<uint32_t>(best);
  VkMemoryAllocateInfo info{VK_STRUCTURE_TYPE_MEMORY_ALLOCATE_INFO};
  info.allocationSize = requirements.size;
  info.memoryTypeIndex = allocation.type_index;
  VkResult allocated = take_injected_fault(FaultSite::allocation);
  if (allocated == VK_SUCCESS)
    allocated = vkAllocateMemory(device_, &info, nullptr, &allocation.memory);
  VK_CHECK(allocated, "allocating " + std::to_string(requirements.size) + " bytes for " + what);
  const VkMemoryPropertyFlags flags = properties_.memoryTypes[best].propertyFlags;
  const VkMemoryPropertyFlags mappable =
      VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT | VK_MEMORY_PROPERTY_HOST_COHERENT_BIT;
  if ((flags & mappable) == mappable) {
    const VkResult result =
        vkMapMemory(device_, allocation.memory, 0, VK_WHOLE_SIZE, 0, &allocation.mapped);
    if (result != VK_SUCCESS) {
      vkFreeMemory(device_, allocation.memory, nullptr);
      throw_vk_error(result, "vkMapMemory", "mapping memory for " + what, __FILE__, __LINE__);
    }
  }
  ++stats_.live_allocations;
  stats_.live_bytes += allocation.size;
  stats_.peak_allocations = std::max(stats_.peak_allocations, stats_.live_allocations);
  stats_.peak_bytes = std::max(stats_.peak_bytes, stats_.live_bytes);
  return allocation;
}

void MemoryAllocator::free(Allocation& allocation) {
  if (!allocation.memory) return;
  vkFreeMemory(device_, allocation.memory, nullptr);  // also unmaps
  --stats_.live_allocations;
  stats_.live_bytes -= allocation.size;
  allocation = Allocation{};
}

DeviceMemory::DeviceMemory(MemoryAllocator& allocator, const VkMemoryRequirements& requirements,
                           MemoryUsage usage, const std::string& what)
    : allocator_(&allocator), allocation_(allocator.allocate(requirements, usage, what)) {}

namespace {

// The calls that differ between buffers and images.
VkMemoryRequirements requirements_of(VkDevice device, VkBuffer buffer) {
  VkMemoryRequirements requirements;
  vkGetBufferMemoryRequirements(device, buffer, &requirements);
  return requirements;
}
VkMemoryRequirements requirements_of(VkDevice device, VkImage image) {
  VkMemoryRequirements requirements;
  vkGetImageMemoryRequirements(device, image, &requirements);
  return requirements;
}
VkResult bind(VkDevice device, VkBuffer buffer, VkDeviceMemory memory) {
  return vkBindBufferMemory(device, buffer, memory, 0);
}
VkResult bind(VkDevice device, VkImage image, VkDeviceMemory memory) {
  return vkBindImageMemory(device, image, memory, 0);
}

template <class Resource>
DeviceMemory allocate_and_bind(MemoryAllocator& allocator, VkDevice device, Resource resource,
                               MemoryUsage usage, const std::string& what) {
  DeviceMemory memory(allocator, requirements_of(device, resource), usage, what);
  VK_CHECK(bind(device, resource, memory.handle()), "binding memory to " + what);
  return memory;
}

}  // namespace

DeviceMemory DeviceMemory::bound_to(MemoryAllocator& allocator, VkDevice device, VkBuffer buffer,
                                    MemoryUsage usage, const std::string& what) {
  return allocate_and_bind(allocator, device, buffer, usage, what);
}

DeviceMemory DeviceMemory::bound_to(MemoryAllocator& allocator, VkDevice device, VkImage image,
                                    MemoryUsage usage, const std::string& what) {
  return allocate_and_bind(allocator, device, image, usage, what);
}

DeviceMemory::~DeviceMemory() {
  release();
}

DeviceMemory::DeviceMemory(DeviceMemory&& other) noexcept
    : allocator_(std::exchange(other.allocator_, nullptr)),
      allocation_(std::exchange(other.allocation_, Allocation{})) {}

DeviceMemory& DeviceMemory::operator=(DeviceMemory&& other) noexcept {
  if (this != &other) {
    release();
    allocator_ = std::exchange(other.allocator_, nullptr);
    allocation_ = std::exchange(other.allocation_, Allocation{});
  }
  return *this;
}

void DeviceMemory::release() {
  if (allocator_) allocator_->free(allocation_);
  allocator_ = nullptr;
}

}  // namespace versor::gpu
