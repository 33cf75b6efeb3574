#include "versor/render/passes/deferred_lighting_pass.h"

#include "shared/deferred.h"
#include "shared/environment.h"
#include "shared/shadow.h"
#include "versor/gpu/binding_list.h"
#include "versor/gpu/commands.h"
#include "versor/render/passes/draw_bindings.h"

namespace versor::render {

DeferredLightingPass::DeferredLightingPass(gpu::Context& context)
    : program_(gpu::Program::compute(
          context, VERSOR_GPU_BINDINGS(VERSOR_DEFERRED_BINDINGS), 0,
          {"deferred_tiles.comp", "deferred_lighting.comp", "deferred_lighting_tbn.comp"})),
      cull_(program_, "deferred_tiles.comp", "deferred tile culling"),
      quat_(program_, "deferred_lighting.comp", "deferred lighting"),
      tbn_(program_, "deferred_lighting_tbn.comp", "deferred lighting reference"),
      texel_sampler_(context, gpu::texel_sampler_desc()) {}

void DeferredLightingPass::record(VkCommandBuffer cmd, const GpuScene& scene,
                                  const GBuffer& gbuffer, VkImageView depth,
                                  TangentPath tangents) const {
  const VkSampler sampler = texel_sampler_.handle();
  const VkImageView orientation =
      tangents == TangentPath::quat ? gbuffer.orientation().view() : gbuffer.tbn_normal().view();
  gpu::DescriptorPush push;
  push.image(VERSOR_DEFERRED_BINDING_DEPTH, depth, sampler)
      .image(VERSOR_DEFERRED_BINDING_ORIENTATION, orientation, sampler)
      .image(VERSOR_DEFERRED_BINDING_BASE_COLOR, gbuffer.base_color().view(), sampler)
      .image(VERSOR_DEFERRED_BINDING_SURFACE, gbuffer.surface().view(), sampler)
      .image(VERSOR_DEFERRED_BINDING_LAYERS, gbuffer.layers().view(), sampler)
      .buffer(VERSOR_DEFERRED_BINDING_LIGHTS, scene.lights().handle())
      .buffer(VERSOR_DEFERRED_BINDING_LIGHT_SPHERES, scene.light_spheres().handle())
      .buffer(VERSOR_DEFERRED_BINDING_SHADING, scene.shading_slots().handle())
      .buffer(VERSOR_DEFERRED_BINDING_VIEW, scene.view().handle())
      .storage_image(VERSOR_DEFERRED_BINDING_LIT, gbuffer.lit().view())
      .buffer(VERSOR_DEFERRED_BINDING_TILE_LIGHTS, gbuffer.tile_lights().handle());
  // Only the reference variant has (and reads) a tangent target.
  if (tangents == TangentPath::tbn)
    push.image(VERSOR_DEFERRED_BINDING_TBN_TANGENT, gbuffer.tbn_tangent().view(), sampler);
  push_environment(push, scene.environment());
  push_shadows(push, scene.shadows());
  const auto groups = [](uint32_t n) { return (n + 7) / 8; };  // both shaders: 8 x 8 invocations
  // The previous frame's lighting read the lists this culling overwrites.
  gpu::memory_barrier(cmd, VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT, VK_ACCESS_2_NONE,
                      VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT, VK_ACCESS_2_NONE);
  program_.bind(cmd, cull_.handle());
  program_.push(cmd, push);
  const VkExtent2D tiles = gbuffer.tile_count();
  vkCmdDispatch(cmd, groups(tiles.width), groups(tiles.height), 1);
  gpu::memory_barrier(cmd, VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT,
                      VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT, VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT,
                      VK_ACCESS_2_SHADER_STORAGE_READ_BIT);
  program_.bind(cmd, (tangents == TangentPath::quat ? quat_ : tbn_).handle(scene));
  const VkExtent2D extent = gbuffer.extent();
  vkCmdDispatch(cmd, groups(extent.width), groups(extent.height), 1);
}

}  // namespace versor::render
