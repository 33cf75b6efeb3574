#include "versor/render/passes/forward_pass.h"

#include "versor/gpu/context.h"
#include "versor/render/passes/draw_bindings.h"
#include "versor/render/passes/draw_loop.h"

namespace versor::render {

ForwardPass::ForwardPass(gpu::Context& context, VkFormat color_format)
    : context_(context),
      vertex_1light_(context, "forward.vert"),
      fragment_1light_(context, "forward.frag"),
      vertex_many_(context, "surface_frame.vert"),
      fragment_many_(context, "forward_many.frag"),
      layout_(make_quat_draw_layout(context)),
      culled_1light_(context, layout_,
                     mesh_pipeline_desc(vertex_1light_, fragment_1light_, {color_format},
                                        kDepthFormat, false, "forward, one light")),
      double_sided_1light_(context, layout_,
                           mesh_pipeline_desc(vertex_1light_, fragment_1light_, {color_format},
                                              kDepthFormat, true, "forward, one light")),
      culled_many_(context, layout_,
                   mesh_pipeline_desc(vertex_many_, fragment_many_, {color_format}, kDepthFormat,
                                      false, "forward, many lights")),
      double_sided_many_(context, layout_,
                         mesh_pipeline_desc(vertex_many_, fragment_many_, {color_format},
                                            kDepthFormat, true, "forward, many lights")) {}

void ForwardPass::record(VkCommandBuffer cmd, const GpuScene& scene, VkExtent2D extent,
                         uint32_t view) const {
  const uint32_t lights = scene.light_count();
  const bool one = lights <= 1;
  const ShadowedPipeline& culled = one ? culled_1light_ : culled_many_;
  const ShadowedPipeline& double_sided = one ? double_sided_1light_ : double_sided_many_;
  record_draws(context_, cmd, scene, extent, view, layout_, culled.handle(scene),
               double_sided.handle(scene),
               [&](const GpuDraw& draw, const GpuMesh&, const GpuMaterialTextures& textures) {
                 return quat_draw_descriptors(scene, draw, textures);
               });
}

}  // namespace versor::render
