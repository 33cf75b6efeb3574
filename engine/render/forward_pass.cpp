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
      vertex_many_(context, "surface_frame.vert"),
      fragment_many_(context, "forward_many.frag"),
      layout_(make_quat_draw_layout(context)),
      culled_(
          context, layout_,
          mesh_pipeline_desc(vertex_, fragment_, {color_format}, kDepthFormat, false, "forward")),
      double_sided_(
          context, layout_,
          mesh_pipeline_desc(vertex_, fragment_, {color_format}, kDepthFormat, true, "forward")),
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
  const bool one = lights <= 1, many = lights > VERSOR_FORWARD_MAX_LIGHTS;
  const ShadowedPipeline& culled = one ? culled_1light_ : many ? culled_many_ : culled_;
  const ShadowedPipeline& double_sided = one    ? double_sided_1light_
                                         : many ? double_sided_many_
                                                : double_sided_;
  record_draws(context_, cmd, scene, extent, view, layout_, culled.handle(scene),
               double_sided.handle(scene),
               [&](const GpuDraw& draw, const GpuMesh&, const GpuMaterialTextures& textures) {
                 return quat_draw_descriptors(scene, draw, textures);
               });
}

}  // namespace versor::render
