// The loop the opaque passes share: viewport and scissor, then per opaque draw (blended ones are
// the blend pass's) the pipeline (culled or double-sided), the pass's descriptors, the draw
// constants and the indexed draw.
#pragma once

#include <vulkan/vulkan.h>

#include "versor/gpu/pipeline.h"
#include "versor/render/draw_bindings.h"
#include "versor/render/gpu_scene.h"

namespace versor::render {

// `describe(draw, mesh, textures)` returns the gpu::DescriptorPush of one draw.
template <class Describe>
void record_draws(gpu::Context& context, VkCommandBuffer cmd, const GpuScene& scene,
                  VkExtent2D extent, const gpu::PipelineLayout& layout, VkPipeline culled,
                  VkPipeline double_sided, Describe&& describe) {
  set_viewport(cmd, extent);
  constexpr VkShaderStageFlags stages = VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_FRAGMENT_BIT;
  VkPipeline bound = VK_NULL_HANDLE;
  for (const GpuDraw& draw : scene.draws()) {
    if (draw.blended) continue;
    const VkPipeline pipeline = draw.double_sided ? double_sided : culled;
    if (pipeline != bound) {
      vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, pipeline);
      bound = pipeline;
    }
    const GpuMesh& mesh = scene.meshes()[draw.mesh];
    const GpuMaterialTextures& textures = scene.material_textures()[draw.constants.material_index];
    describe(draw, mesh, textures).push(context, cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, layout);
    vkCmdPushConstants(cmd, layout.handle(), stages, 0, sizeof(draw.constants), &draw.constants);
    vkCmdBindIndexBuffer(cmd, mesh.indices.handle(), 0, mesh.index_type);
    vkCmdDrawIndexed(cmd, mesh.index_count, draw.instance_count, 0, 0, 0);
  }
}

}  // namespace versor::render
