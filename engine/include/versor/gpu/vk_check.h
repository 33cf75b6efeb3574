// VK_CHECK: every Vulkan call whose failure is an error goes through it. On failure it throws
// versor::Error naming the call, the VkResult by name, what was being done, and file:line.
// Expected non-success results (VK_TIMEOUT, VK_SUBOPTIMAL_KHR, out of date) are handled where
// they occur instead.
#pragma once

#include <vulkan/vulkan.h>

#include <string>

#include "versor/error.h"

namespace versor::gpu {

// What VK_CHECK throws for VK_ERROR_DEVICE_LOST: nothing recorded on that device will run again,
// so whoever owns it must stop using it (versor::Renderer does, see renderer.h).
class DeviceLost : public Error {
 public:
  using Error::Error;
};

// "VK_ERROR_OUT_OF_DEVICE_MEMORY", or "VkResult(-1000...)" for a value this build does not know.
std::string vk_result_name(VkResult result);

[[noreturn]] void throw_vk_error(VkResult result, const char* call, const std::string& doing,
                                 const char* file, int line);

}  // namespace versor::gpu

// `doing` says what the call was for, e.g. "creating the offscreen colour image".
#define VK_CHECK(call, doing)                                                               \
  do {                                                                                      \
    const VkResult versor_vk_result_ = (call);                                              \
    if (versor_vk_result_ != VK_SUCCESS) {                                                  \
      ::versor::gpu::throw_vk_error(versor_vk_result_, #call, (doing), __FILE__, __LINE__); \
    }                                                                                       \
  } while (false)
