// A VkBuffer with its own memory. Move-only; destroyed with its owner, which must outlive any
// GPU work that uses it (the caller waits for that work first).
#pragma once

#include <vulkan/vulkan.h>

#include <cstddef>
#include <span>
#include <string>

#include "versor/gpu/memory.h"

namespace versor::gpu {

class Context;

class Buffer {
 public:
  Buffer() = default;
  // Throws versor::Error naming `name` when creation or allocation fails. Precondition: size > 0.
  Buffer(Context& context, VkDeviceSize size, VkBufferUsageFlags usage, MemoryUsage memory,
         std::string name);
  ~Buffer();
  Buffer(Buffer&& other) noexcept;
  Buffer& operator=(Buffer&& other) noexcept;
  Buffer(const Buffer&) = delete;
  Buffer& operator=(const Buffer&) = delete;

  VkBuffer handle() const { return buffer_; }
  VkDeviceSize size() const { return size_; }
  const std::string& name() const { return name_; }
  // Non-null when the memory is host-visible (always for upload and readback buffers).
  void* mapped() const { return allocation_.mapped; }

 private:
  void release();

  Context* context_ = nullptr;
  VkBuffer buffer_ = VK_NULL_HANDLE;
  VkDeviceSize size_ = 0;
  Allocation allocation_;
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
