#include "versor/render/passes/forward_pass.h"

#include "versor/gpu/context.h"
#include "versor/render/passes/draw_bindings.h"
#include "versor/render/passes/draw_loop.h"

namespace versor::render {

namespace {

gpu::GraphicsPipelineDesc desc(const gpu::Program& program, bool one_light, VkFormat color_format,
                               bool double_sided) {
  return mesh_pipeline_desc(program.shader(one_light ? "forward.vert" : "surface_frame.vert"),
                            program.shader(one_light ? "forward.frag" : "forward_many.frag"),
                            {color_format}, ForwardPass::kDepthFormat, double_sided,
                            one_light ? "forward, one light" : "forward, many lights");
}

}  // namespace

ForwardPass::ForwardPass(gpu::Context& context, VkFormat color_format)
    : program_(quat_draw_program(
          context, {"forward.vert", "forward.frag", "surface_frame.vert", "forward_many.frag"})),
      culled_1light_(program_, desc(program_, true, color_format, false)),
      double_sided_1light_(program_, desc(program_, true, color_format, true)),
      culled_many_(program_, desc(program_, false, color_format, false)),
      double_sided_many_(program_, desc(program_, false, color_format, true)) {}

void ForwardPass::record(VkCommandBuffer cmd, const GpuScene& scene, VkExtent2D extent,
                         uint32_t view) const {
  const uint32_t lights = scene.light_count();
  const bool one = lights <= 1;
  const ShadowedPipeline& culled = one ? culled_1light_ : culled_many_;
  const ShadowedPipeline& double_sided = one ? double_sided_1light_ : double_sided_many_;
  record_draws(cmd, program_, scene, extent, view, culled.handle(scene), double_sided.handle(scene),
               [&](const GpuDraw& draw, const GpuMesh&, VkDescriptorSet textures) {
                 return quat_draw_descriptors(scene, draw, textures);
               });
}

}  // namespace versor::render
