// The pipeline cache on disk: a context with an empty directory starts with nothing, writes the
// pipelines it made when it goes (what the driver gives: on lavapipe only Vulkan's header), and
// the next context on the same device starts from that file;
// a damaged file or another device's is not read (and is replaced); an empty path keeps nothing.
#include <gtest/gtest.h>

#include <fstream>

#include "shared/culling.h"
#include "versor/gpu/binding_list.h"
#include "versor/gpu/context.h"
#include "versor/gpu/pipeline.h"
#include "versor/gpu/pipeline_cache.h"
#include "versor/gpu/shader.h"

namespace versor::gpu {
namespace {

std::filesystem::path fresh_directory(const char* name) {
  const std::filesystem::path dir = std::filesystem::temp_directory_path() /
                                    ("versor-cache-test-" + std::to_string(::getpid())) / name;
  std::filesystem::remove_all(dir);
  return dir;
}

// One compute pipeline made on the context, so that its cache has something to keep.
void make_a_pipeline(Context& context) {
  const ShaderModule shader(context, "cull.comp");
  constexpr VkShaderStageFlags compute = VK_SHADER_STAGE_COMPUTE_BIT;
  const PipelineLayout layout(context, VERSOR_GPU_BINDINGS(VERSOR_CULL_BINDINGS),
                              sizeof(shader::GpuCullView), compute);
  const Pipeline pipeline(context, layout, shader, "a cached pipeline");
}

ContextOptions options_with(const std::filesystem::path& dir) {
  ContextOptions options;
  options.validation = true;
  options.pipeline_cache_directory = dir.string();
  return options;
}

TEST(PipelineCacheTest, ASecondContextStartsFromTheFirstOnesPipelines) {
  const std::filesystem::path dir = fresh_directory("kept");
  std::filesystem::path file;
  {
    Context first(options_with(dir));
    EXPECT_EQ(first.pipeline_cache_object().loaded_bytes(), 0u);
    make_a_pipeline(first);
    file = first.pipeline_cache_object().file();
    EXPECT_EQ(first.validation_log().count(), 0u);
  }
  ASSERT_TRUE(std::filesystem::exists(file)) << file;
  const auto written = std::filesystem::file_size(file);
  // At least Vulkan's 32-byte header; lavapipe keeps nothing more (it compiles again each start).
  EXPECT_GE(written, 32u);
  {
    Context second(options_with(dir));
    EXPECT_EQ(second.pipeline_cache_object().loaded_bytes(), written);
    make_a_pipeline(second);
    EXPECT_EQ(second.validation_log().count(), 0u);
  }
  std::printf("pipeline cache: %ju bytes written, read back by the next context\n",
              uintmax_t(written));
}

TEST(PipelineCacheTest, ADamagedOrForeignFileIsNotRead) {
  const std::filesystem::path dir = fresh_directory("damaged");
  std::filesystem::path file;
  {
    Context first(options_with(dir));
    make_a_pipeline(first);
    file = first.pipeline_cache_object().file();
  }
  // Another device's header (its vendor changed), then plain damage.
  for (int damage = 0; damage < 2; ++damage) {
    {
      std::fstream f(file, std::ios::in | std::ios::out | std::ios::binary);
      f.seekp(damage == 0 ? 8 : 0);  // vendorID is at 8; at 0 the header length
      const char junk[4] = {'\x5a', '\x5a', '\x5a', '\x5a'};
      f.write(junk, 4);
    }
    Context next(options_with(dir));
    EXPECT_EQ(next.pipeline_cache_object().loaded_bytes(), 0u) << "damage " << damage;
    make_a_pipeline(next);
    EXPECT_EQ(next.validation_log().count(), 0u);
  }
  // And the file was replaced with a good one.
  Context last(options_with(dir));
  EXPECT_GT(last.pipeline_cache_object().loaded_bytes(), 0u);
}

TEST(PipelineCacheTest, AnEmptyPathKeepsNothingOnDisk) {
  Context context(options_with(std::filesystem::path("")));
  make_a_pipeline(context);
  EXPECT_TRUE(context.pipeline_cache_object().file().empty());
  EXPECT_FALSE(context.pipeline_cache_object().save());
  EXPECT_EQ(context.validation_log().count(), 0u);
}

}  // namespace
}  // namespace versor::gpu
