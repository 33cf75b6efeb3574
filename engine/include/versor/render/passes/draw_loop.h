// The loop the opaque passes share: viewport and scissor, then per opaque draw (blended ones are
// the blend pass's) the pipeline (culled or double-sided), the pass's descriptors, the draw
// constants and the indexed draw; or, when the frame culls on the GPU, the same per batch with
// an indirect draw of what the culling pass kept.
#pragma once

#include <vulkan/vulkan.h>

#include "shared/culling.h"
#include "versor/gpu/program.h"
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

// Calls `record(draw, indirect, batch)` for each opaque draw of the frame: when the scene culls,
// once per batch with the batch's first draw (whose descriptors serve the batch: the same mesh
// and material), for an indirect draw of what the culling pass kept; otherwise once per draw that
// is not blended (blended ones are the blend pass's).
template <class Record>
void for_each_opaque_draw(const GpuScene& scene, Record&& record) {
  if (scene.culling()) {
    const DrawBatches& batches = scene.batches();
    for (uint32_t b = 0; b < batches.batches().size(); ++b)
      record(batches.draw_of(scene.draws(), b), true, b);
    return;
  }
  for (const GpuDraw& draw : scene.draws())
    if (!draw.after_opaque) record(draw, false, 0u);
}

// Records one draw of `program` (whose pipeline is bound) with `descriptors` and `constants`:
// indexed, or for `indirect` batch `batch`'s kept copies in view `view`, each of whose first
// instance is its node slot (so the constants name node 0).
inline void record_draw(VkCommandBuffer cmd, const gpu::Program& program, const GpuScene& scene,
                        const GpuDraw& draw, gpu::DescriptorPush&& descriptors,
                        shader::GpuDrawConstants constants, bool indirect, uint32_t batch,
                        uint32_t view) {
  const GpuMesh& mesh = scene.meshes()[draw.mesh];
  program.push(cmd, descriptors);
  if (indirect) constants.node_index = 0;
  program.push_constants(cmd, constants);
  vkCmdBindIndexBuffer(cmd, mesh.indices.handle(), 0, mesh.index_type);
  if (indirect)
    record_batch(cmd, scene.batches(), batch, view);
  else
    vkCmdDrawIndexed(cmd, mesh.index_count, draw.instance_count, 0, 0, 0);
}

// The opaque passes' loop: `describe(draw, mesh, textures)` returns the gpu::DescriptorPush of
// one draw, drawn with `culled` or, for a double-sided material, `double_sided`. When the scene
// culls this frame, each batch is one indirect draw of what the culling pass kept for the camera
// in `view` (DrawBatches::kCameraView, or kCameraLateView for the late occlusion phase). Without
// culling every draw is in kCameraView and the late phase draws nothing.
template <class Describe>
void record_draws(VkCommandBuffer cmd, const gpu::Program& program, const GpuScene& scene,
                  VkExtent2D extent, uint32_t view, VkPipeline culled, VkPipeline double_sided,
                  Describe&& describe) {
  if (!scene.culling() && view != DrawBatches::kCameraView) return;
  set_viewport(cmd, extent);
  VkPipeline bound = VK_NULL_HANDLE;
  for_each_opaque_draw(scene, [&](const GpuDraw& draw, bool indirect, uint32_t batch) {
    const VkPipeline pipeline = draw.double_sided ? double_sided : culled;
    if (pipeline != bound) {
      program.bind(cmd, pipeline);
      bound = pipeline;
    }
    const GpuMesh& mesh = scene.meshes()[draw.mesh];
    const VkDescriptorSet textures = scene.material_textures(draw.constants.material_index);
    record_draw(cmd, program, scene, draw, describe(draw, mesh, textures), draw.constants, indirect,
                batch, view);
  });
}

}  // namespace versor::render
