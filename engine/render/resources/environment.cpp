#include "versor/render/resources/environment.h"

#include <chrono>
#include <cmath>
#include <vector>

#include <glm/gtc/packing.hpp>

#include "shared/environment.h"
#include "versor/error.h"
#include "versor/gpu/binding_list.h"
#include "versor/gpu/commands.h"
#include "versor/gpu/context.h"
#include "versor/gpu/pipeline.h"
#include "versor/gpu/shader.h"

namespace versor::render {

namespace {

constexpr VkFormat kLightFormat = VK_FORMAT_R16G16B16A16_SFLOAT;
constexpr VkPipelineStageFlags2 kCompute = VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT;
constexpr VkPipelineStageFlags2 kReaders =
    VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT | VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT;

double since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start)
      .count();
}

gpu::Image light_image(gpu::Context& context, VkExtent2D extent, uint32_t levels,
                       const std::string& name) {
  gpu::ImageDesc desc;
  desc.extent = extent;
  desc.format = kLightFormat;
  desc.usage = VK_IMAGE_USAGE_STORAGE_BIT | VK_IMAGE_USAGE_SAMPLED_BIT;
  desc.name = name;
  desc.mip_levels = levels;
  desc.level_views = true;
  return gpu::Image(context, desc);
}

// Equirectangular images wrap around horizontally and stop at the poles.
gpu::SamplerDesc around_desc() {
  gpu::SamplerDesc around;
  around.wrap_u = VK_SAMPLER_ADDRESS_MODE_REPEAT;
  around.wrap_v = VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_EDGE;
  return around;
}

gpu::SamplerDesc clamped_desc() {
  gpu::SamplerDesc clamped;
  clamped.mipmaps = false;
  clamped.wrap_u = clamped.wrap_v = VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_EDGE;
  return clamped;
}

}  // namespace

Environment::Environment(gpu::Context& context, const EnvironmentImage& image)
    : name_(image.name),
      specular_sampler_(context, around_desc()),
      table_sampler_(context, clamped_desc()) {
  if (image.width == 0 || image.height == 0 ||
      image.radiance.size() != size_t(image.width) * image.height)
    throw Error("environment '" + image.name + "' has no pixels or not width x height of them");
  const uint32_t limit = context.properties().limits.maxImageDimension2D;
  if (image.width > limit || image.height > limit)
    throw Error("environment '" + image.name + "' is " + std::to_string(image.width) + "x" +
                std::to_string(image.height) + ", but " + context.device_name() +
                " makes images of at most " + std::to_string(limit) + " a side");
  const auto start = std::chrono::steady_clock::now();
  std::vector<uint16_t> half(image.radiance.size() * 4);
  for (size_t i = 0; i < image.radiance.size(); ++i) {
    for (int c = 0; c < 3; ++c) half[4 * i + c] = glm::packHalf1x16(image.radiance[i][c]);
    half[4 * i + 3] = glm::packHalf1x16(1.0f);
  }
  radiance_ = gpu::upload_texture(
      context, {image.width, image.height, reinterpret_cast<const uint8_t*>(half.data()), false,
                true, "environment " + image.name, kLightFormat, 8});
  upload_ms_ = since(start);

  const auto prefilter_start = std::chrono::steady_clock::now();
  irradiance_ = gpu::Buffer(context, sizeof(shader::GpuIrradiance),
                            VK_BUFFER_USAGE_STORAGE_BUFFER_BIT | VK_BUFFER_USAGE_UNIFORM_BUFFER_BIT,
                            gpu::MemoryUsage::upload, "environment " + image.name + " irradiance");
  constexpr uint32_t width = VERSOR_ENVIRONMENT_SPECULAR_WIDTH;
  specular_ = light_image(context, {width, width / 2}, VERSOR_ENVIRONMENT_SPECULAR_LEVELS,
                          "environment " + image.name + " specular");
  brdf_table_ = light_image(context, {VERSOR_BRDF_TABLE_SIZE, VERSOR_BRDF_TABLE_SIZE}, 1,
                            "split-sum BRDF table");

  constexpr VkShaderStageFlags stage = VK_SHADER_STAGE_COMPUTE_BIT;
  gpu::PipelineLayout layout(context, VERSOR_GPU_BINDINGS(VERSOR_PREFILTER_BINDINGS),
                             sizeof(shader::GpuPrefilterConstants), stage);
  gpu::ShaderModule irradiance_shader(context, "environment_irradiance.comp");
  gpu::ShaderModule specular_shader(context, "environment_specular.comp");
  gpu::ShaderModule table_shader(context, "brdf_table.comp");
  gpu::Pipeline irradiance_pass(context, layout, irradiance_shader, "environment irradiance");
  gpu::Pipeline specular_pass(context, layout, specular_shader, "environment specular");
  gpu::Pipeline table_pass(context, layout, table_shader, "split-sum BRDF table");
  gpu::Sampler source_sampler(context, around_desc());

  const uint32_t source_levels = radiance_.desc().mip_levels;
  uint32_t sh_level = 0;
  while (sh_level + 1 < source_levels && (image.width >> sh_level) > VERSOR_ENVIRONMENT_SH_WIDTH)
    ++sh_level;
  gpu::submit_and_wait(context, "prefiltering environment " + image.name, [&](VkCommandBuffer cmd) {
    for (const gpu::Image* target : {&specular_, &brdf_table_}) {
      gpu::transition_image(
          cmd, {target->handle(), VK_IMAGE_ASPECT_COLOR_BIT, VK_IMAGE_LAYOUT_UNDEFINED,
                VK_IMAGE_LAYOUT_GENERAL, VK_PIPELINE_STAGE_2_NONE, VK_ACCESS_2_NONE, kCompute,
                VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT, 0, target->desc().mip_levels});
    }
    const auto run = [&](const gpu::Pipeline& pass, VkImageView output, VkExtent2D groups,
                         const shader::GpuPrefilterConstants& constants) {
      gpu::DescriptorPush push;
      push.image(VERSOR_PREFILTER_BINDING_SOURCE, radiance_.view(), source_sampler.handle())
          .storage_image(VERSOR_PREFILTER_BINDING_OUTPUT, output)
          .buffer(VERSOR_PREFILTER_BINDING_SH, irradiance_.handle());
      vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, pass.handle());
      push.push(context, cmd, VK_PIPELINE_BIND_POINT_COMPUTE, layout);
      vkCmdPushConstants(cmd, layout.handle(), stage, 0, sizeof(constants), &constants);
      vkCmdDispatch(cmd, groups.width, groups.height, 1);
    };
    const vec4 source_size(0.0f, float(image.width), float(image.height), 0.0f);
    run(irradiance_pass, brdf_table_.view(), {1, 1},
        {glm::uvec4(0, 0, source_levels, sh_level), source_size});
    for (uint32_t level = 0; level < VERSOR_ENVIRONMENT_SPECULAR_LEVELS; ++level) {
      const uint32_t w = std::max(1u, width >> level), h = std::max(1u, (width / 2) >> level);
      const float roughness = float(level) / float(VERSOR_ENVIRONMENT_SPECULAR_LEVELS - 1);
      run(specular_pass, specular_.level_view(level), {(w + 7) / 8, (h + 7) / 8},
          {glm::uvec4(w, h, source_levels, 0),
           vec4(roughness, source_size.y, source_size.z, 0.0f)});
    }
    run(table_pass, brdf_table_.view(),
        {(VERSOR_BRDF_TABLE_SIZE + 7) / 8, (VERSOR_BRDF_TABLE_SIZE + 7) / 8},
        {glm::uvec4(0), source_size});
    for (const gpu::Image* target : {&specular_, &brdf_table_}) {
      gpu::transition_image(
          cmd,
          {target->handle(), VK_IMAGE_ASPECT_COLOR_BIT, VK_IMAGE_LAYOUT_GENERAL,
           VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL, kCompute, VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT,
           kReaders, VK_ACCESS_2_SHADER_SAMPLED_READ_BIT, 0, target->desc().mip_levels});
    }
    gpu::memory_barrier(cmd, kCompute, VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT,
                        kReaders | VK_PIPELINE_STAGE_2_HOST_BIT,
                        VK_ACCESS_2_UNIFORM_READ_BIT | VK_ACCESS_2_HOST_READ_BIT);
  });
  prefilter_ms_ = since(prefilter_start);
}

std::shared_ptr<const Environment> Environment::sky(gpu::Context& context) {
  // One sky per Context, made on first use: scenes made one after another share it instead of
  // prefiltering it again.
  return std::static_pointer_cast<const Environment>(
      context.shared_object("versor.render.environment.sky", [&]() -> std::shared_ptr<void> {
        return std::make_shared<Environment>(context, procedural_sky());
      }));
}

}  // namespace versor::render
