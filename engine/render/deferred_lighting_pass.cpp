#include "versor/render/deferred_lighting_pass.h"

#include "shared/deferred.h"

namespace versor::render {

namespace {

constexpr VkShaderStageFlags kCompute = VK_SHADER_STAGE_COMPUTE_BIT;
constexpr VkDescriptorType kStorage = VK_DESCRIPTOR_TYPE_STORAGE_BUFFER;
constexpr VkDescriptorType kSampled = VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER;

gpu::SamplerDesc texel_sampler_desc() {
  gpu::SamplerDesc desc;
  desc.mag = VK_FILTER_NEAREST;
  desc.min = VK_FILTER_NEAREST;
  desc.mip = VK_SAMPLER_MIPMAP_MODE_NEAREST;
  desc.mipmaps = false;
  desc.wrap_u = VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_EDGE;
  desc.wrap_v = VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_EDGE;
  return desc;
}

}  // namespace

DeferredLightingPass::DeferredLightingPass(gpu::Context& context)
    : context_(context),
      quat_shader_(context, "deferred_lighting.comp"),
      tbn_shader_(context, "deferred_lighting_tbn.comp"),
      layout_(context,
              {{VERSOR_DEFERRED_BINDING_DEPTH, kSampled, kCompute},
               {VERSOR_DEFERRED_BINDING_SURFACE, kSampled, kCompute},
               {VERSOR_DEFERRED_BINDING_MATERIAL, kSampled, kCompute},
               {VERSOR_DEFERRED_BINDING_LIGHTS, kStorage, kCompute},
               {VERSOR_DEFERRED_BINDING_LIGHT_SPHERES, kStorage, kCompute},
               {VERSOR_DEFERRED_BINDING_SHADING, kStorage, kCompute},
               {VERSOR_DEFERRED_BINDING_FRAME, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, kCompute},
               {VERSOR_DEFERRED_BINDING_OUTPUT, VK_DESCRIPTOR_TYPE_STORAGE_IMAGE, kCompute}},
              0, 0),
      quat_(context, layout_, quat_shader_, "deferred lighting"),
      tbn_(context, layout_, tbn_shader_, "deferred lighting reference"),
      texel_sampler_(context, texel_sampler_desc()) {}

void DeferredLightingPass::record(VkCommandBuffer cmd, const GpuScene& scene,
                                  const GBuffer& gbuffer, VkImageView depth, FrameKind kind) const {
  const VkSampler sampler = texel_sampler_.handle();
  const VkImageView surface =
      kind == FrameKind::quat ? gbuffer.orientation().view() : gbuffer.tbn_normal().view();
  gpu::DescriptorPush push;
  push.image(VERSOR_DEFERRED_BINDING_DEPTH, depth, sampler)
      .image(VERSOR_DEFERRED_BINDING_SURFACE, surface, sampler)
      .image(VERSOR_DEFERRED_BINDING_MATERIAL, gbuffer.material().view(), sampler)
      .buffer(VERSOR_DEFERRED_BINDING_LIGHTS, kStorage, scene.lights().handle())
      .buffer(VERSOR_DEFERRED_BINDING_LIGHT_SPHERES, kStorage, scene.light_spheres().handle())
      .buffer(VERSOR_DEFERRED_BINDING_SHADING, kStorage, scene.shading_slots().handle())
      .buffer(VERSOR_DEFERRED_BINDING_FRAME, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER,
              scene.deferred_frame().handle())
      .storage_image(VERSOR_DEFERRED_BINDING_OUTPUT, gbuffer.lit().view());
  vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_COMPUTE,
                    (kind == FrameKind::quat ? quat_ : tbn_).handle());
  push.push(context_, cmd, VK_PIPELINE_BIND_POINT_COMPUTE, layout_);
  const VkExtent2D extent = gbuffer.extent();
  vkCmdDispatch(cmd, (extent.width + VERSOR_TILE_SIZE - 1) / VERSOR_TILE_SIZE,
                (extent.height + VERSOR_TILE_SIZE - 1) / VERSOR_TILE_SIZE, 1);
}

}  // namespace versor::render
