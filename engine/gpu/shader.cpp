#include "versor/gpu/shader.h"

#include <cstdlib>
#include <fstream>

#include "versor/error.h"
#include "versor/gpu/context.h"
#include "versor/gpu/vk_check.h"

namespace versor::gpu {

namespace fs = std::filesystem;

namespace {

std::vector<fs::path>& added_directories() {
  static std::vector<fs::path> directories;
  return directories;
}

}  // namespace

void add_shader_directory(const fs::path& directory) {
  added_directories().push_back(directory);
}

std::vector<fs::path> shader_search_path() {
  std::vector<fs::path> path;
  if (const char* env = std::getenv("VERSOR_SHADER_DIR")) path.emplace_back(env);
  const auto& added = added_directories();
  path.insert(path.end(), added.rbegin(), added.rend());
  std::error_code error;
  const fs::path exe = fs::read_symlink("/proc/self/exe", error);
  if (!error) {
    path.push_back(exe.parent_path().parent_path() / "shaders");
    path.push_back(exe.parent_path().parent_path() / "share" / "versor" / "shaders");
  }
  path.emplace_back(VERSOR_SHADER_INSTALL_DIR);  // where `cmake --install` put them
  path.emplace_back(VERSOR_SHADER_BUILD_DIR);
  return path;
}

fs::path find_shader(const std::string& name) {
  std::string searched;
  for (const fs::path& dir : shader_search_path()) {
    const fs::path candidate = dir / (name + ".spv");
    if (fs::exists(candidate)) return candidate;
    searched += "\n  " + dir.string();
  }
  throw Error("shader " + name + ".spv not found; searched:" + searched +
              "\n(set VERSOR_SHADER_DIR to the directory holding the compiled shaders)");
}

ShaderModule::ShaderModule(Context& context, const std::string& name) {
  const fs::path file = find_shader(name);
  std::ifstream in(file, std::ios::binary | std::ios::ate);
  if (!in) throw Error("cannot open shader " + file.string());
  const auto size = static_cast<size_t>(in.tellg());
  if (size == 0 || size % 4 != 0) {
    throw Error("shader " + file.string() + " is not SPIR-V (size " + std::to_string(size) +
                " bytes)");
  }
  std::vector<uint32_t> code(size / 4);
  in.seekg(0);
  in.read(reinterpret_cast<char*>(code.data()), static_cast<std::streamsize>(size));
  if (!in || code[0] != 0x07230203u) throw Error("shader " + file.string() + " is not SPIR-V");
  VkShaderModuleCreateInfo info{VK_STRUCTURE_TYPE_SHADER_MODULE_CREATE_INFO};
  info.codeSize = size;
  info.pCode = code.data();
  VkShaderModule module = VK_NULL_HANDLE;
  VK_CHECK(vkCreateShaderModule(context.device(), &info, nullptr, &module),
           "loading shader " + file.string());
  module_ = {context.device(), module};
}

}  // namespace versor::gpu
