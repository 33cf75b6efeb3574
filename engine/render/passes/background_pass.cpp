#include "versor/render/passes/background_pass.h"

#include "shared/draw.h"
#include "shared/environment.h"
#include "versor/gpu/binding_list.h"
#include "versor/render/passes/draw_bindings.h"

namespace versor::render {

namespace {

gpu::GraphicsPipelineDesc background_desc(const gpu::ShaderModule& vertex,
                                          const gpu::ShaderModule& fragment, VkFormat color_format,
                                          VkFormat depth_format) {
  gpu::GraphicsPipelineDesc desc;
  desc.vertex = &vertex;
  desc.fragment = &fragment;
  desc.color_formats = {color_format};
  desc.depth_format = depth_format;
  desc.depth_compare = VK_COMPARE_OP_GREATER_OR_EQUAL;  // at depth 0: only where nothing is
  desc.depth_write = false;
  desc.cull_mode = VK_CULL_MODE_NONE;
  desc.name = "background";
  return desc;
}

}  // namespace

BackgroundPass::BackgroundPass(gpu::Context& context, VkFormat color_format, VkFormat depth_format)
    : context_(context),
      vertex_(context, "background.vert"),
      fragment_(context, "background.frag"),
      layout_(context, VERSOR_GPU_BINDINGS(VERSOR_BACKGROUND_BINDINGS), 0, 0),
      pipeline_(context, layout_, background_desc(vertex_, fragment_, color_format, depth_format)) {
}

void BackgroundPass::record(VkCommandBuffer cmd, const GpuScene& scene, VkExtent2D extent) const {
  set_viewport(cmd, extent);
  vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, pipeline_.handle());
  gpu::DescriptorPush push;
  push.buffer(VERSOR_DRAW_BINDING_VIEW, scene.view().handle());
  push_environment(push, scene.environment());
  push.push(context_, cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, layout_);
  vkCmdDraw(cmd, 6, 1, 0, 0);
}

}  // namespace versor::render
