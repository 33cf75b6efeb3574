#include "versor/gpu/vk_check.h"

#include <filesystem>

#include "versor/error.h"

namespace versor::gpu {

std::string vk_result_name(VkResult result) {
  switch (result) {
#define VERSOR_RESULT_CASE(name) \
  case name:                     \
    return #name;
    VERSOR_RESULT_CASE(VK_SUCCESS)
    VERSOR_RESULT_CASE(VK_NOT_READY)
    VERSOR_RESULT_CASE(VK_TIMEOUT)
    VERSOR_RESULT_CASE(VK_EVENT_SET)
    VERSOR_RESULT_CASE(VK_EVENT_RESET)
    VERSOR_RESULT_CASE(VK_INCOMPLETE)
    VERSOR_RESULT_CASE(VK_ERROR_OUT_OF_HOST_MEMORY)
    VERSOR_RESULT_CASE(VK_ERROR_OUT_OF_DEVICE_MEMORY)
    VERSOR_RESULT_CASE(VK_ERROR_INITIALIZATION_FAILED)
    VERSOR_RESULT_CASE(VK_ERROR_DEVICE_LOST)
    VERSOR_RESULT_CASE(VK_ERROR_MEMORY_MAP_FAILED)
    VERSOR_RESULT_CASE(VK_ERROR_LAYER_NOT_PRESENT)
    VERSOR_RESULT_CASE(VK_ERROR_EXTENSION_NOT_PRESENT)
    VERSOR_RESULT_CASE(VK_ERROR_FEATURE_NOT_PRESENT)
    VERSOR_RESULT_CASE(VK_ERROR_INCOMPATIBLE_DRIVER)
    VERSOR_RESULT_CASE(VK_ERROR_TOO_MANY_OBJECTS)
    VERSOR_RESULT_CASE(VK_ERROR_FORMAT_NOT_SUPPORTED)
    VERSOR_RESULT_CASE(VK_ERROR_FRAGMENTED_POOL)
    VERSOR_RESULT_CASE(VK_ERROR_UNKNOWN)
    VERSOR_RESULT_CASE(VK_ERROR_OUT_OF_POOL_MEMORY)
    VERSOR_RESULT_CASE(VK_ERROR_INVALID_EXTERNAL_HANDLE)
    VERSOR_RESULT_CASE(VK_ERROR_FRAGMENTATION)
    VERSOR_RESULT_CASE(VK_ERROR_INVALID_OPAQUE_CAPTURE_ADDRESS)
    VERSOR_RESULT_CASE(VK_PIPELINE_COMPILE_REQUIRED)
    VERSOR_RESULT_CASE(VK_ERROR_SURFACE_LOST_KHR)
    VERSOR_RESULT_CASE(VK_ERROR_NATIVE_WINDOW_IN_USE_KHR)
    VERSOR_RESULT_CASE(VK_SUBOPTIMAL_KHR)
    VERSOR_RESULT_CASE(VK_ERROR_OUT_OF_DATE_KHR)
    VERSOR_RESULT_CASE(VK_ERROR_INCOMPATIBLE_DISPLAY_KHR)
    VERSOR_RESULT_CASE(VK_ERROR_VALIDATION_FAILED_EXT)
    VERSOR_RESULT_CASE(VK_ERROR_INVALID_SHADER_NV)
#undef VERSOR_RESULT_CASE
    default:
      return "VkResult(" + std::to_string(static_cast<int>(result)) + ")";
  }
}

void throw_vk_error(VkResult result, const char* call, const std::string& doing, const char* file,
                    int line) {
  const std::string message = "Vulkan error " + vk_result_name(result) + " while " + doing + " (" +
                              call + " at " + std::filesystem::path(file).filename().string() +
                              ":" + std::to_string(line) + ")";
  if (result == VK_ERROR_DEVICE_LOST) throw DeviceLost(message);
  throw Error(message);
}

}  // namespace versor::gpu
