#include "versor/render/forward_pass.h"

#include "versor/gpu/context.h"
#include "versor/render/draw_bindings.h"
#include "versor/render/draw_loop.h"

namespace versor::render {

ForwardPass::ForwardPass(gpu::Context& context, VkFormat color_format)
    : context_(context),
      vertex_(context, "forward.vert"),
      fragment_(context, "forward.frag"),
      vertex_1light_(context, "forward_1light.vert"),
      fragment_1light_(context, "forward_1light.frag"),
      layout_(make_quat_draw_layout(context)),
      culled_(context, layout_,
              mesh_pipeline_desc(vertex_, fragment_, {color_format}, kDepthFormat, false, "forward")),
      double_sided_(context, layout_,
                    mesh_pipeline_desc(vertex_, fragment_, {color_format}, kDepthFormat, true,
                                       "forward")),
      culled_1light_(context, layout_,
                     mesh_pipeline_desc(vertex_1light_, fragment_1light_, {color_format},
                                        kDepthFormat, false, "forward, one light")),
      double_sided_1light_(context, layout_,
                           mesh_pipeline_desc(vertex_1light_, fragment_1light_, {color_format},
                                              kDepthFormat, true, "forward, one light")) {}

void ForwardPass::record(VkCommandBuffer cmd, const GpuScene& scene, VkExtent2D extent) const {
  const bool one_light = scene.light_count() <= 1;
  record_draws(context_, cmd, scene, extent, layout_,
               (one_light ? culled_1light_ : culled_).handle(),
               (one_light ? double_sided_1light_ : double_sided_).handle(),
               [&](const GpuDraw&, const GpuMesh& mesh, const GpuMaterialTextures& textures) {
                 return quat_draw_descriptors(scene, mesh, textures);
               });
}

}  // namespace versor::render
