// Collects what the Khronos validation layer reports through VK_EXT_debug_utils.
//
// Every warning or error message is counted and kept; programs decide what a message means
// (tests fail on any, see tests/support/gpu_test.h; versor-view exits non-zero with --validation).
#pragma once

#include <vulkan/vulkan.h>

#include <mutex>
#include <string>
#include <vector>

namespace versor::gpu {

class ValidationLog {
 public:
  // Called from the debug messenger, possibly from driver threads.
  void record(VkDebugUtilsMessageSeverityFlagBitsEXT severity, const char* message);

  size_t count() const;
  // The messages recorded so far (at most the first 100, to bound memory on a runaway loop).
  std::vector<std::string> messages() const;
  void clear();

  // When set, every message is also printed to stderr as it arrives (the default).
  void set_echo(bool echo);

 private:
  mutable std::mutex mutex_;
  std::vector<std::string> messages_;
  size_t count_ = 0;
  bool echo_ = true;
};

// The callback to install in VkDebugUtilsMessengerCreateInfoEXT; user data is a ValidationLog*.
VKAPI_ATTR VkBool32 VKAPI_CALL validation_callback(VkDebugUtilsMessageSeverityFlagBitsEXT severity,
                                                   VkDebugUtilsMessageTypeFlagsEXT types,
                                                   const VkDebugUtilsMessengerCallbackDataEXT* data,
                                                   void* user_data);

}  // namespace versor::gpu
