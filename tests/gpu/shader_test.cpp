#include "versor/gpu/shader.h"

#include <gtest/gtest.h>

#include <sys/wait.h>

#include <cstdint>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "built_shader_modules.h"
#include "gpu_test.h"
#include "refusal.h"
#include "versor/error.h"

namespace versor::gpu {
namespace {

using ShaderTest = test::GpuTest;

TEST_F(ShaderTest, FoundIndependentlyOfTheWorkingDirectory) {
  const std::filesystem::path original = std::filesystem::current_path();
  std::filesystem::current_path(std::filesystem::temp_directory_path());
  EXPECT_NO_THROW({ ShaderModule module(context(), "forward.vert"); });
  std::filesystem::current_path(original);
}

TEST_F(ShaderTest, MissingShaderNamesTheFileAndWhereItLooked) {
  const std::string message = test::error_message(
      [&] { ShaderModule module(context(), "no_such_shader.frag"); }, "expected an error");
  EXPECT_NE(message.find("shader no_such_shader.frag.spv not found"), std::string::npos) << message;
  EXPECT_NE(message.find("VERSOR_SHADER_DIR"), std::string::npos) << message;
}

// spirv-val's verdict on `file` for Vulkan 1.3: empty when it is valid, else its exit status and
// output.
std::string spirv_val_errors(const std::filesystem::path& file) {
  const std::string command =
      std::string(VERSOR_SPIRV_VAL) + " --target-env vulkan1.3 '" + file.string() + "' 2>&1";
  std::FILE* pipe = popen(command.c_str(), "r");
  if (!pipe) return "cannot run " + command;
  std::string output;
  char buffer[512];
  while (std::fgets(buffer, sizeof buffer, pipe)) output += buffer;
  const int status = pclose(pipe);
  if (WIFEXITED(status) && WEXITSTATUS(status) == 0) return "";
  return "spirv-val exit status " + std::to_string(WEXITSTATUS(status)) + ": " + output;
}

// Every module the build produces (the list CMake wrote, so that a module that was not built
// fails here): the file is SPIR-V, spirv-val accepts it, and the engine finds that same file and
// makes a VkShaderModule of it without a validation message.
TEST_F(ShaderTest, EveryBuiltShaderIsSpirV) {
  // The build compiles 43 modules; fewer than 40 in its list means the list lost them.
  ASSERT_GE(std::size(test::kBuiltShaderModules), 40u) << "the build's list of shader modules";
  for (const char* module : test::kBuiltShaderModules) {
    const std::filesystem::path file = module;
    SCOPED_TRACE(file.string());
    std::ifstream in(file, std::ios::binary);
    const std::vector<char> bytes((std::istreambuf_iterator<char>(in)),
                                  std::istreambuf_iterator<char>());
    if (bytes.size() < 20) {  // the header alone is five words
      ADD_FAILURE() << (in ? "shorter than a SPIR-V header" : "cannot be read");
      continue;
    }
    uint32_t magic = 0;
    std::memcpy(&magic, bytes.data(), sizeof magic);
    EXPECT_EQ(magic, 0x07230203u) << "not SPIR-V";
    EXPECT_EQ(spirv_val_errors(file), "");
    const std::string name = file.stem().string();  // forward.vert.spv -> forward.vert
    EXPECT_TRUE(std::filesystem::equivalent(find_shader(name), file)) << find_shader(name);
    EXPECT_NO_THROW({ ShaderModule shader_module(context(), name); });
    expect_validation_silent();
  }
}

TEST_F(ShaderTest, AFileThatIsNotSpirVIsRefused) {
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / "versor-shader-test";
  std::filesystem::create_directories(dir);
  {
    std::FILE* f = std::fopen((dir / "broken.vert.spv").c_str(), "wb");
    std::fputs("not spir-v!!", f);
    std::fclose(f);
  }
  setenv("VERSOR_SHADER_DIR", dir.c_str(), 1);
  try {
    ShaderModule module(context(), "broken.vert");
    ADD_FAILURE() << "expected an error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("is not SPIR-V"), std::string::npos) << e.what();
  }
  unsetenv("VERSOR_SHADER_DIR");
}

}  // namespace
}  // namespace versor::gpu
