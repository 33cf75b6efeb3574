// The loop the opaque passes share: viewport and scissor, then per opaque draw (blended ones are
// the blend pass's) the pipeline (culled or double-sided), the pass's descriptors, the draw
// constants and the indexed draw; or, when the frame culls on the GPU, the same per batch with
// an indirect draw of what the culling pass kept.
#pragma once

#include <vulkan/vulkan.h>

#include "shared/culling.h"
#include "versor/gpu/pipeline.h"
#include "versor/render/passes/draw_bindings.h"
#include "versor/render/resources/gpu_scene.h"

namespace versor::render {

// Records batch `b`'s indirect draw for view `view`: the commands the culling pass kept, each
// one copy whose first instance is its node slot (so the constants name node 0).
inline void record_batch(VkCommandBuffer cmd, const DrawBatches& batches, uint32_t b,
                         uint32_t view) {
  const DrawBatch& batch = batches.batches()[b];
  constexpr VkDeviceSize kCommand = VERSOR_CULL_COMMAND_WORDS * 4;
  vkCmdDrawIndexedIndirectCount(
      cmd, batches.commands().handle(),
      VkDeviceSize(batches.first_command(view) + batch.first_command) * kCommand,
      batches.counts().handle(), VkDeviceSize(batches.first_count(view) + b) * 4, batch.candidates,
      uint32_t(kCommand));
}

// `describe(draw, mesh, textures)` returns the gpu::DescriptorPush of one draw. When the scene
// culls this frame, each batch is one indirect draw of what the culling pass kept for the camera
// in `view` (DrawBatches::kCameraView, or kCameraLateView for the late occlusion phase); its first
// draw's descriptors serve the batch (the same mesh and material). Without culling every draw is
// in kCameraView and the late phase draws nothing.
template <class Describe>
void record_draws(gpu::Context& context, VkCommandBuffer cmd, const GpuScene& scene,
                  VkExtent2D extent, uint32_t view, const gpu::PipelineLayout& layout,
                  VkPipeline culled, VkPipeline double_sided, Describe&& describe) {
  if (!scene.culling() && view != DrawBatches::kCameraView) return;
  set_viewport(cmd, extent);
  constexpr VkShaderStageFlags stages = VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_FRAGMENT_BIT;
  VkPipeline bound = VK_NULL_HANDLE;
  // One draw, or (indirect) batch `batch`'s kept copies, whose first instance is the node slot.
  const auto record = [&](const GpuDraw& draw, bool indirect, uint32_t batch) {
    const VkPipeline pipeline = draw.double_sided ? double_sided : culled;
    if (pipeline != bound) {
      vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, pipeline);
      bound = pipeline;
    }
    const GpuMesh& mesh = scene.meshes()[draw.mesh];
    const GpuMaterialTextures& textures = scene.material_textures()[draw.constants.material_index];
    describe(draw, mesh, textures).push(context, cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, layout);
    shader::GpuDrawConstants constants = draw.constants;
    if (indirect) constants.node_index = 0;
    vkCmdPushConstants(cmd, layout.handle(), stages, 0, sizeof(constants), &constants);
    vkCmdBindIndexBuffer(cmd, mesh.indices.handle(), 0, mesh.index_type);
    if (indirect)
      record_batch(cmd, scene.batches(), batch, view);
    else
      vkCmdDrawIndexed(cmd, mesh.index_count, draw.instance_count, 0, 0, 0);
  };
  if (scene.culling()) {
    const DrawBatches& batches = scene.batches();
    for (uint32_t b = 0; b < batches.batches().size(); ++b)
      record(batches.draw_of(scene.draws(), b), true, b);
    return;
  }
  for (const GpuDraw& draw : scene.draws())
    if (!draw.blended) record(draw, false, 0);
}

}  // namespace versor::render
