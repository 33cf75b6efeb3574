#include "versor/render/passes/gbuffer_pass.h"

#include "versor/render/passes/draw_bindings.h"
#include "versor/render/passes/draw_loop.h"
#include "versor/render/passes/forward_pass.h"
#include "versor/render/resources/gbuffer.h"

namespace versor::render {

namespace {

gpu::GraphicsPipelineDesc desc(const gpu::ShaderModule& vertex, const gpu::ShaderModule& fragment,
                               TangentPath tangents, bool double_sided) {
  return mesh_pipeline_desc(vertex, fragment, GBuffer::target_formats(tangents),
                            ForwardPass::kDepthFormat, double_sided,
                            tangents == TangentPath::quat ? "G-buffer" : "G-buffer reference");
}

}  // namespace

GBufferPass::GBufferPass(gpu::Context& context)
    : context_(context),
      quat_vertex_(context, "surface_frame.vert"),
      quat_fragment_(context, "gbuffer.frag"),
      tbn_vertex_(context, "forward_tbn.vert"),
      tbn_fragment_(context, "gbuffer_tbn.frag"),
      quat_layout_(make_quat_draw_layout(context)),
      tbn_layout_(make_tbn_draw_layout(context)),
      quat_culled_(context, quat_layout_,
                   desc(quat_vertex_, quat_fragment_, TangentPath::quat, false)),
      quat_double_sided_(context, quat_layout_,
                         desc(quat_vertex_, quat_fragment_, TangentPath::quat, true)),
      tbn_culled_(context, tbn_layout_, desc(tbn_vertex_, tbn_fragment_, TangentPath::tbn, false)),
      tbn_double_sided_(context, tbn_layout_,
                        desc(tbn_vertex_, tbn_fragment_, TangentPath::tbn, true)) {}

void GBufferPass::record(VkCommandBuffer cmd, const GpuScene& scene, VkExtent2D extent,
                         TangentPath tangents, uint32_t view) const {
  if (tangents == TangentPath::quat) {
    record_draws(context_, cmd, scene, extent, view, quat_layout_, quat_culled_.handle(),
                 quat_double_sided_.handle(),
                 [&](const GpuDraw& draw, const GpuMesh&, const GpuMaterialTextures& textures) {
                   return quat_draw_descriptors(scene, draw, textures);
                 });
  } else {
    record_draws(context_, cmd, scene, extent, view, tbn_layout_, tbn_culled_.handle(),
                 tbn_double_sided_.handle(),
                 [&](const GpuDraw& draw, const GpuMesh&, const GpuMaterialTextures& textures) {
                   return tbn_draw_descriptors(scene, draw, textures);
                 });
  }
}

}  // namespace versor::render
