// One Vulkan object owned by a wrapper: the device it was made on and its handle, destroyed by
// `Destroy` (vkDestroyPipeline, vkDestroySampler, ...) when the owner goes or is moved over.
// Moving leaves the source empty. The move-only wrappers (ShaderModule, Pipeline, PipelineLayout,
// Sampler) keep their objects in these, so that destruction and move semantics are written once.
#pragma once

#include <vulkan/vulkan.h>

#include <utility>

namespace versor::gpu {

template <class Handle, auto Destroy>
class UniqueHandle {
 public:
  UniqueHandle() = default;
  // Takes ownership of `handle` (VK_NULL_HANDLE: none), made on `device`.
  UniqueHandle(VkDevice device, Handle handle) : device_(device), handle_(handle) {}
  ~UniqueHandle() { reset(); }
  UniqueHandle(UniqueHandle&& other) noexcept
      : device_(other.device_), handle_(std::exchange(other.handle_, VK_NULL_HANDLE)) {}
  UniqueHandle& operator=(UniqueHandle&& other) noexcept {
    if (this != &other) {
      reset();
      device_ = other.device_;
      handle_ = std::exchange(other.handle_, VK_NULL_HANDLE);
    }
    return *this;
  }
  UniqueHandle(const UniqueHandle&) = delete;
  UniqueHandle& operator=(const UniqueHandle&) = delete;

  Handle get() const { return handle_; }
  VkDevice device() const { return device_; }

  // Destroys the object now (nothing when there is none).
  void reset() {
    if (handle_ != VK_NULL_HANDLE) Destroy(device_, handle_, nullptr);
    handle_ = VK_NULL_HANDLE;
  }

 private:
  VkDevice device_ = VK_NULL_HANDLE;
  Handle handle_ = VK_NULL_HANDLE;
};

}  // namespace versor::gpu
