#include "versor/render/effects/surface_sampler.h"

#include "shared/surface_bake.h"
#include "versor/error.h"
#include "versor/gpu/binding_list.h"
#include "versor/gpu/commands.h"

namespace versor::render {

namespace {

constexpr VkShaderStageFlags kCompute = VK_SHADER_STAGE_COMPUTE_BIT;

}  // namespace

gpu::DescriptorPush& push_surface_sampling(gpu::DescriptorPush& push, const BakedSurface& baked,
                                           const SurfaceDistribution& tables, VkSampler sampler) {
  return push.buffer(VERSOR_SURFACE_SAMPLING_BINDING_TEXELS, tables.texels.handle())
      .buffer(VERSOR_SURFACE_SAMPLING_BINDING_CUMULATIVE, tables.cumulative.handle())
      .image(VERSOR_SURFACE_SAMPLING_BINDING_POSITION, baked.position.view(), sampler)
      .image(VERSOR_SURFACE_SAMPLING_BINDING_ORIENTATION, baked.orientation.view(), sampler);
}

SurfaceSampler::SurfaceSampler(gpu::Context& context)
    : context_(context),
      shader_(context, "surface_samples.comp"),
      layout_(context, VERSOR_GPU_BINDINGS(VERSOR_SURFACE_SAMPLES_BINDINGS),
              sizeof(shader::GpuSurfaceSamplingConstants), kCompute),
      pipeline_(context, layout_, shader_, "surface samples"),
      texel_sampler_(context, gpu::texel_sampler_desc()) {}

SurfaceDistribution upload_surface_distribution(gpu::Context& context,
                                                const AreaDistribution& distribution,
                                                const std::string& name) {
  if (distribution.texels.empty())
    throw Error(name +
                ": no texel of the bake is covered by the surface, so nothing can be "
                "sampled on it (does the mesh have TEXCOORD_0 inside the baked rectangle?)");
  const VkBufferUsageFlags usage = VK_BUFFER_USAGE_STORAGE_BUFFER_BIT;
  return {gpu::create_buffer_with_data(context, std::span<const uint32_t>(distribution.texels),
                                       usage, name + " covered texels"),
          gpu::create_buffer_with_data(context, std::span<const uint32_t>(distribution.cumulative),
                                       usage, name + " cumulative areas"),
          uint32_t(distribution.texels.size()), distribution.total_area};
}

void SurfaceSampler::record(VkCommandBuffer cmd, const BakedSurface& baked,
                            const SurfaceDistribution& tables, uint32_t seed, uint32_t count,
                            const gpu::Buffer& samples) const {
  if (count == 0) return;
  vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, pipeline_.handle());
  gpu::DescriptorPush push;
  push_surface_sampling(push, baked, tables, texel_sampler_.handle())
      .buffer(VERSOR_SURFACE_SAMPLING_BINDING_SAMPLES, samples.handle());
  push.push(context_, cmd, VK_PIPELINE_BIND_POINT_COMPUTE, layout_);
  const shader::GpuSurfaceSamplingConstants constants{
      glm::uvec4(count, tables.covered, seed, baked.extent.width)};
  vkCmdPushConstants(cmd, layout_.handle(), kCompute, 0, sizeof(constants), &constants);
  vkCmdDispatch(cmd, (count + VERSOR_SURFACE_SAMPLING_GROUP - 1) / VERSOR_SURFACE_SAMPLING_GROUP, 1,
                1);
  gpu::memory_barrier(cmd, VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT, VK_ACCESS_2_SHADER_WRITE_BIT,
                      VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT |
                          VK_PIPELINE_STAGE_2_VERTEX_SHADER_BIT | VK_PIPELINE_STAGE_2_HOST_BIT,
                      VK_ACCESS_2_SHADER_READ_BIT | VK_ACCESS_2_HOST_READ_BIT);
}

}  // namespace versor::render
