// A VkBuffer with its own memory. Move-only; destroyed with its owner, which must outlive any
// GPU work that uses it (the caller waits for that work first).
#pragma once

#include <vulkan/vulkan.h>

#include <cstddef>
#include <span>
#include <string>

#include "versor/gpu/memory.h"
#include "versor/gpu/unique_handle.h"

namespace versor::gpu {

class Context;

class Buffer {
 public:
  Buffer() = default;
  // Throws versor::Error naming `name` when creation or allocation fails. Precondition: size > 0.
  Buffer(Context& context, VkDeviceSize size, VkBufferUsageFlags usage, MemoryUsage memory,
         std::string name);

  VkBuffer handle() const { return buffer_.get(); }
  VkDeviceSize size() const { return size_; }
  const std::string& name() const { return name_; }
  // Non-null when the memory is host-visible (always for upload and readback buffers).
  void* mapped() const { return memory_.mapped(); }

 private:
  DeviceMemory memory_;  // before the buffer, which is destroyed first
  UniqueHandle<VkBuffer, vkDestroyBuffer> buffer_;
  VkDeviceSize size_ = 0;
  std::string name_;
};

// A device-local buffer holding `bytes`: written directly when its memory is host-visible,
// otherwise through a staging buffer and a copy that this call waits for.
// Precondition: bytes is not empty.
Buffer create_buffer_with_data(Context& context, std::span<const std::byte> bytes,
                               VkBufferUsageFlags usage, const std::string& name);

template <class T>
Buffer create_buffer_with_data(Context& context, std::span<const T> items, VkBufferUsageFlags usage,
                               const std::string& name) {
  return create_buffer_with_data(context, std::as_bytes(items), usage, name);
}

}  // namespace versor::gpu
