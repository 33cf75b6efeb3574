// Finding and loading the SPIR-V modules the build compiled from shaders/*.glsl.
//
// Search order, first hit wins, so nothing depends on the current directory:
//   1. $VERSOR_SHADER_DIR
//   2. <directory of the executable>/../shaders              (the build tree: build/bin ->
//   build/shaders)
//   3. <directory of the executable>/../share/versor/shaders (an installed tree)
//   4. the build tree's shader directory, fixed at compile time
#pragma once

#include <vulkan/vulkan.h>

#include <filesystem>
#include <string>
#include <vector>

namespace versor::gpu {

class Context;

// The directories searched, in order (those that do not exist included).
std::vector<std::filesystem::path> shader_search_path();

// Path of `name` (e.g. "forward.vert" for forward.vert.spv). Throws versor::Error listing the
// directories searched when it is in none of them.
std::filesystem::path find_shader(const std::string& name);

class ShaderModule {
 public:
  // Loads name.spv (see find_shader). Throws versor::Error naming the file when it is missing,
  // unreadable or not SPIR-V, or when the device rejects it.
  ShaderModule(Context& context, const std::string& name);
  ~ShaderModule();
  ShaderModule(const ShaderModule&) = delete;
  ShaderModule& operator=(const ShaderModule&) = delete;

  VkShaderModule handle() const { return module_; }

 private:
  VkDevice device_ = VK_NULL_HANDLE;
  VkShaderModule module_ = VK_NULL_HANDLE;
};

}  // namespace versor::gpu
