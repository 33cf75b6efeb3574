#include "versor/render/passes/background_pass.h"

#include "shared/draw.h"
#include "shared/environment.h"
#include "versor/gpu/binding_list.h"
#include "versor/render/passes/draw_bindings.h"

namespace versor::render {

namespace {

gpu::GraphicsPipelineDesc background_desc(const gpu::Program& program, VkFormat color_format,
                                          VkFormat depth_format) {
  gpu::GraphicsPipelineDesc desc;
  desc.vertex = &program.shader("background.vert");
  desc.fragment = &program.shader("background.frag");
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
    : program_(gpu::Program::graphics(context, VERSOR_GPU_BINDINGS(VERSOR_BACKGROUND_BINDINGS), 0,
                                      {"background.vert", "background.frag"})),
      pipeline_(context, program_.layout(), background_desc(program_, color_format, depth_format)) {
}

void BackgroundPass::record(VkCommandBuffer cmd, const GpuScene& scene, VkExtent2D extent) const {
  set_viewport(cmd, extent);
  program_.bind(cmd, pipeline_.handle());
  gpu::DescriptorPush push;
  push.buffer(VERSOR_DRAW_BINDING_VIEW, scene.view().handle());
  push_environment(push, scene.environment());
  program_.push(cmd, push);
  vkCmdDraw(cmd, 6, 1, 0, 0);
}

}  // namespace versor::render
