#include "versor/gpu/validation.h"

#include <cstdio>

namespace versor::gpu {

namespace {
constexpr size_t kMaxKeptMessages = 100;
}

void ValidationLog::record(VkDebugUtilsMessageSeverityFlagBitsEXT severity, const char* message) {
  const char* level =
      (severity & VK_DEBUG_UTILS_MESSAGE_SEVERITY_ERROR_BIT_EXT) != 0 ? "error" : "warning";
  std::string text = std::string("validation ") + level + ": " + (message ? message : "(no text)");
  std::lock_guard lock(mutex_);
  ++count_;
  if (echo_) std::fprintf(stderr, "%s\n", text.c_str());
  if (messages_.size() < kMaxKeptMessages) messages_.push_back(std::move(text));
}

size_t ValidationLog::count() const {
  std::lock_guard lock(mutex_);
  return count_;
}

std::vector<std::string> ValidationLog::messages() const {
  std::lock_guard lock(mutex_);
  return messages_;
}

void ValidationLog::clear() {
  std::lock_guard lock(mutex_);
  messages_.clear();
  count_ = 0;
}

void ValidationLog::set_echo(bool echo) {
  std::lock_guard lock(mutex_);
  echo_ = echo;
}

VKAPI_ATTR VkBool32 VKAPI_CALL validation_callback(VkDebugUtilsMessageSeverityFlagBitsEXT severity,
                                                   VkDebugUtilsMessageTypeFlagsEXT /*types*/,
                                                   const VkDebugUtilsMessengerCallbackDataEXT* data,
                                                   void* user_data) {
  static_cast<ValidationLog*>(user_data)->record(severity, data ? data->pMessage : nullptr);
  return VK_FALSE;  // never abort the call: the caller decides what a message means
}

}  // namespace versor::gpu
