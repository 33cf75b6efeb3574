#include "versor/render/effects/surface_frames_pass.h"

#include <algorithm>

#include "shared/surface_bake.h"
#include "versor/gpu/binding_list.h"
#include "versor/render/passes/draw_bindings.h"
#include "versor/render/passes/forward_pass.h"

namespace versor::render {

namespace {

constexpr VkShaderStageFlags kVertex = VK_SHADER_STAGE_VERTEX_BIT;

gpu::GraphicsPipelineDesc desc(const gpu::ShaderModule& vertex, const gpu::ShaderModule& fragment,
                               VkFormat color_format) {
  gpu::GraphicsPipelineDesc d =
      overlay_pipeline_desc(vertex, fragment, color_format, "surface frames");
  d.topology = VK_PRIMITIVE_TOPOLOGY_LINE_LIST;
  return d;
}

}  // namespace

SurfaceFramesPass::SurfaceFramesPass(gpu::Context& context, VkFormat color_format)
    : context_(context),
      vertex_(context, "surface_frames.vert"),
      fragment_(context, "surface_frames.frag"),
      layout_(context, VERSOR_GPU_BINDINGS(VERSOR_SURFACE_FRAMES_BINDINGS),
              sizeof(shader::GpuSurfaceFramesConstants), kVertex),
      pipeline_(context, layout_, desc(vertex_, fragment_, color_format)),
      texel_sampler_(context, gpu::texel_sampler_desc()) {}

void SurfaceFramesPass::record(VkCommandBuffer cmd, const GpuScene& scene,
                               const BakedSurface& baked, uint32_t texel_step, float length,
                               VkExtent2D extent) const {
  texel_step = std::max(texel_step, 1u);
  const uint32_t columns = baked.extent.width / texel_step, rows = baked.extent.height / texel_step;
  if (columns == 0 || rows == 0) return;
  set_viewport(cmd, extent);
  vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, pipeline_.handle());
  gpu::DescriptorPush push;
  push.image(VERSOR_SURFACE_FRAMES_BINDING_POSITION, baked.position.view(), texel_sampler_.handle())
      .image(VERSOR_SURFACE_FRAMES_BINDING_ORIENTATION, baked.orientation.view(),
             texel_sampler_.handle())
      .buffer(VERSOR_SURFACE_FRAMES_BINDING_VIEW, scene.view().handle());
  push.push(context_, cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, layout_);
  const shader::GpuSurfaceFramesConstants constants{glm::uvec4(texel_step, columns, rows, 0),
                                                    vec4(length, 0.0f, 0.0f, 0.0f)};
  vkCmdPushConstants(cmd, layout_.handle(), kVertex, 0, sizeof(constants), &constants);
  vkCmdDraw(cmd, 6, columns * rows, 0, 0);
}

}  // namespace versor::render
