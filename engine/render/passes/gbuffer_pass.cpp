#include "versor/render/passes/gbuffer_pass.h"

#include "versor/render/passes/draw_bindings.h"
#include "versor/render/passes/draw_loop.h"
#include "versor/render/passes/forward_pass.h"
#include "versor/render/resources/gbuffer.h"

namespace versor::render {

namespace {

gpu::GraphicsPipelineDesc desc(const gpu::Program& program, TangentPath tangents,
                               bool double_sided) {
  const bool quat = tangents == TangentPath::quat;
  return mesh_pipeline_desc(program.shader(quat ? "surface_frame.vert" : "forward_tbn.vert"),
                            program.shader(quat ? "gbuffer.frag" : "gbuffer_tbn.frag"),
                            GBuffer::target_formats(tangents), ForwardPass::kDepthFormat,
                            double_sided, quat ? "G-buffer" : "G-buffer reference");
}

}  // namespace

GBufferPass::GBufferPass(gpu::Context& context)
    : quat_(quat_draw_program(context, {"surface_frame.vert", "gbuffer.frag"})),
      tbn_(tbn_draw_program(context, {"forward_tbn.vert", "gbuffer_tbn.frag"})),
      quat_culled_(quat_, desc(quat_, TangentPath::quat, false)),
      quat_double_sided_(quat_, desc(quat_, TangentPath::quat, true)),
      tbn_culled_(tbn_, desc(tbn_, TangentPath::tbn, false)),
      tbn_double_sided_(tbn_, desc(tbn_, TangentPath::tbn, true)) {}

void GBufferPass::record(VkCommandBuffer cmd, const GpuScene& scene, VkExtent2D extent,
                         TangentPath tangents, uint32_t view) const {
  if (tangents == TangentPath::quat) {
    record_draws(cmd, quat_, scene, extent, view, quat_culled_.handle(),
                 quat_double_sided_.handle(),
                 [&](const GpuDraw& draw, const GpuMesh&, VkDescriptorSet textures) {
                   return quat_draw_descriptors(scene, draw, textures);
                 });
  } else {
    record_draws(cmd, tbn_, scene, extent, view, tbn_culled_.handle(), tbn_double_sided_.handle(),
                 [&](const GpuDraw& draw, const GpuMesh&, VkDescriptorSet textures) {
                   return tbn_draw_descriptors(scene, draw, textures);
                 });
  }
}

}  // namespace versor::render
