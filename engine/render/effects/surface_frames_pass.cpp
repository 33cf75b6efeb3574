#include "versor/render/effects/surface_frames_pass.h"

#include <algorithm>

#include "shared/surface_bake.h"
#include "versor/gpu/binding_list.h"
#include "versor/render/passes/draw_bindings.h"
#include "versor/render/passes/forward_pass.h"

namespace versor::render {

namespace {

gpu::GraphicsPipelineDesc desc(const gpu::Program& program, VkFormat color_format) {
  gpu::GraphicsPipelineDesc d = overlay_pipeline_desc(
      program, "surface_frames.vert", "surface_frames.frag", color_format, "surface frames");
  d.topology = VK_PRIMITIVE_TOPOLOGY_LINE_LIST;
  return d;
}

}  // namespace

SurfaceFramesPass::SurfaceFramesPass(gpu::Context& context, VkFormat color_format)
    : program_(gpu::Program::graphics(context, VERSOR_GPU_BINDINGS(VERSOR_SURFACE_FRAMES_BINDINGS),
                                      sizeof(shader::GpuSurfaceFramesConstants),
                                      {"surface_frames.vert", "surface_frames.frag"},
                                      VK_SHADER_STAGE_VERTEX_BIT)),
      pipeline_(program_, desc(program_, color_format)),
      texel_sampler_(context, gpu::texel_sampler_desc()) {}

void SurfaceFramesPass::record(VkCommandBuffer cmd, const GpuScene& scene,
                               const BakedSurface& baked, uint32_t texel_step, float length,
                               VkExtent2D extent) const {
  texel_step = std::max(texel_step, 1u);
  const uint32_t columns = baked.extent.width / texel_step, rows = baked.extent.height / texel_step;
  if (columns == 0 || rows == 0) return;
  set_viewport(cmd, extent);
  program_.bind(cmd, pipeline_.handle());
  gpu::DescriptorPush push;
  push.image(VERSOR_SURFACE_FRAMES_BINDING_POSITION, baked.position.view(), texel_sampler_.handle())
      .image(VERSOR_SURFACE_FRAMES_BINDING_ORIENTATION, baked.orientation.view(),
             texel_sampler_.handle())
      .buffer(VERSOR_SURFACE_FRAMES_BINDING_VIEW, scene.view().handle());
  program_.push(cmd, push);
  const shader::GpuSurfaceFramesConstants constants{glm::uvec4(texel_step, columns, rows, 0),
                                                    vec4(length, 0.0f, 0.0f, 0.0f)};
  program_.push_constants(cmd, constants);
  vkCmdDraw(cmd, 6, columns * rows, 0, 0);
}

}  // namespace versor::render
