#include "versor/gpu/shader.h"

#include <gtest/gtest.h>

#include <filesystem>

#include "gpu_test.h"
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
  try {
    ShaderModule module(context(), "no_such_shader.frag");
    FAIL() << "expected an error";
  } catch (const Error& e) {
    const std::string message = e.what();
    EXPECT_NE(message.find("shader no_such_shader.frag.spv not found"), std::string::npos)
        << message;
    EXPECT_NE(message.find("VERSOR_SHADER_DIR"), std::string::npos) << message;
  }
}

TEST_F(ShaderTest, EveryBuiltShaderIsSpirV) {
  // The build validated each module with spirv-val; here the engine loads each one.
  for (const char* name : {"forward.vert", "forward.frag", "quat_parity.comp"}) {
    EXPECT_NO_THROW({ ShaderModule module(context(), name); }) << name;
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
