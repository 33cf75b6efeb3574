#include "versor/render/effects/fur_pass.h"

#include "shared/fur.h"
#include "shared/shadow.h"
#include "versor/gpu/binding_list.h"
#include "versor/render/passes/draw_bindings.h"
#include "versor/render/passes/forward_pass.h"

namespace versor::render {

namespace {

gpu::GraphicsPipelineDesc fur_shadow_desc(const gpu::ShaderModule& vertex) {
  gpu::GraphicsPipelineDesc d;
  d.vertex = &vertex;
  d.depth_format = ShadowMaps::kFormat;
  d.cull_mode = VK_CULL_MODE_NONE;
  // As the shadow pass biases its casters (reverse-Z: away from the light is negative).
  d.depth_bias_constant = -1.0f;
  d.depth_bias_slope = -1.0f;
  d.name = "fur shadow casters";
  return d;
}

}  // namespace

FurPass::FurPass(gpu::Context& context, VkFormat color_format)
    : program_(gpu::Program::graphics(context, VERSOR_GPU_BINDINGS(VERSOR_FUR_DRAW_BINDINGS),
                                      sizeof(shader::GpuFurDraw),
                                      {"fur.vert", "fur.frag", "fur_shadow.vert"})),
      pipeline_(program_,
                overlay_pipeline_desc(program_, "fur.vert", "fur.frag", color_format, "fur")),
      shadow_(program_, fur_shadow_desc(program_.shader("fur_shadow.vert"))) {}

void FurPass::push(VkCommandBuffer cmd, const GpuScene& scene, const SurfaceFur& fur,
                   const FurLook& look, uint32_t view, bool shadow_pass) const {
  gpu::DescriptorPush push;
  push.buffer(VERSOR_FUR_DRAW_BINDING_POINTS, fur.points().handle())
      .buffer(VERSOR_FUR_DRAW_BINDING_VIEW, scene.view().handle());
  // While the shadow pass renders the atlas, a stand-in sits at its binding.
  push_shadows(push, scene.shadows(), shadow_pass);
  program_.push(cmd, push);
  const FurSettings& s = fur.settings();
  const shader::GpuFurDraw constants{
      vec4(look.root_color, look.width), vec4(look.tip_color, look.shininess),
      glm::uvec4(s.strands, s.segments, view, 0u), vec4(look.specular, look.tip_width, 0.0f, 0.0f)};
  program_.push_constants(cmd, constants);
}

void FurPass::record(VkCommandBuffer cmd, const GpuScene& scene, const SurfaceFur& fur,
                     const FurLook& look, VkExtent2D extent) const {
  set_viewport(cmd, extent);
  program_.bind(cmd, pipeline_.handle());
  push(cmd, scene, fur, look, 0, false);
  vkCmdDraw(cmd, 6 * fur.settings().segments, fur.settings().strands, 0, 0);
}

void FurPass::record_shadow(VkCommandBuffer cmd, const GpuScene& scene, const SurfaceFur& fur,
                            const FurLook& look, uint32_t view) const {
  program_.bind(cmd, shadow_.handle());
  push(cmd, scene, fur, look, view, true);
  vkCmdDraw(cmd, 6 * fur.settings().segments, fur.settings().strands, 0, 0);
}

}  // namespace versor::render
