// Finding and loading the SPIR-V modules the build compiled from shaders/*.glsl.
//
// Search order, first hit wins, so nothing depends on the current directory:
//   1. $VERSOR_SHADER_DIR
//   2. directories given to add_shader_directory, latest first (an application linking the
//      installed CMake package gets that installation's directory here automatically)
//   3. <directory of the executable>/../shaders              (the build tree: build/bin ->
//      build/shaders)
//   4. <directory of the executable>/../share/versor/shaders (an installed tree)
//   5. the install prefix's share/versor/shaders and the build tree's shader directory, both
//      fixed when the library was configured
#pragma once

#include <vulkan/vulkan.h>

#include <filesystem>
#include <string>
#include <vector>

#include "versor/gpu/unique_handle.h"

namespace versor::gpu {

class Context;

// The directories searched, in order (those that do not exist included).
std::vector<std::filesystem::path> shader_search_path();

// Adds a directory to search before the executable-relative ones (for an application that ships
// the SPIR-V elsewhere). Call before creating passes; not thread-safe against shader loading.
void add_shader_directory(const std::filesystem::path& directory);

#ifdef VERSOR_PACKAGE_SHADER_DIR
// Set by the installed CMake package (VersorConfig.cmake) on targets that link Versor::engine:
// registers that installation's SPIR-V directory, wherever the package was installed.
inline const bool versor_package_shader_dir_added =
    (add_shader_directory(VERSOR_PACKAGE_SHADER_DIR), true);
#endif

// Path of `name` (e.g. "forward.vert" for forward.vert.spv). Throws versor::Error listing the
// directories searched when it is in none of them.
std::filesystem::path find_shader(const std::string& name);

// Move-only.
class ShaderModule {
 public:
  // Loads name.spv (see find_shader). Throws versor::Error naming the file when it is missing,
  // unreadable or not SPIR-V, or when the device rejects it.
  ShaderModule(Context& context, const std::string& name);

  VkShaderModule handle() const { return module_.get(); }

 private:
  UniqueHandle<VkShaderModule, vkDestroyShaderModule> module_;
};

}  // namespace versor::gpu
