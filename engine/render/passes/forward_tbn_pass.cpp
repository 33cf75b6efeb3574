#include "versor/render/passes/forward_tbn_pass.h"

#include "versor/gpu/context.h"
#include "versor/render/passes/draw_bindings.h"
#include "versor/render/passes/draw_loop.h"

namespace versor::render {

ForwardTbnPass::ForwardTbnPass(gpu::Context& context, VkFormat color_format, VkFormat depth_format)
    : context_(context),
      vertex_(context, "forward_tbn.vert"),
      fragment_(context, "forward_tbn.frag"),
      layout_(make_tbn_draw_layout(context)),
      culled_(context, layout_,
              mesh_pipeline_desc(vertex_, fragment_, {color_format}, depth_format, false,
                                 "forward reference")),
      double_sided_(context, layout_,
                    mesh_pipeline_desc(vertex_, fragment_, {color_format}, depth_format, true,
                                       "forward reference")) {}

void ForwardTbnPass::record(VkCommandBuffer cmd, const GpuScene& scene, VkExtent2D extent,
                            uint32_t view) const {
  record_draws(context_, cmd, scene, extent, view, layout_, culled_.handle(scene),
               double_sided_.handle(scene),
               [&](const GpuDraw& draw, const GpuMesh&, const GpuMaterialTextures& textures) {
                 return tbn_draw_descriptors(scene, draw, textures);
               });
}

}  // namespace versor::render
