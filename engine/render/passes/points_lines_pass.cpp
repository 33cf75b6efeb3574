#include "versor/render/passes/points_lines_pass.h"

#include "shared/points_lines.h"
#include "versor/gpu/binding_list.h"
#include "versor/render/passes/draw_bindings.h"

namespace versor::render {

namespace {

constexpr VkShaderStageFlags kStages = VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_FRAGMENT_BIT;

gpu::GraphicsPipelineDesc desc(const gpu::ShaderModule& vertex, const gpu::ShaderModule& fragment,
                               VkFormat color_format, VkFormat depth_format,
                               VkPrimitiveTopology topology, const char* name) {
  gpu::GraphicsPipelineDesc d =
      mesh_pipeline_desc(vertex, fragment, {color_format}, depth_format, true, name);
  d.topology = topology;
  return d;
}

}  // namespace

PointsLinesPass::PointsLinesPass(gpu::Context& context, VkFormat color_format,
                                 VkFormat depth_format)
    : context_(context),
      vertex_(context, "points_lines.vert"),
      fragment_(context, "points_lines.frag"),
      layout_(context, VERSOR_GPU_BINDINGS(VERSOR_POINTS_BINDINGS),
              sizeof(shader::GpuPointsConstants), kStages),
      points_(context, layout_,
              desc(vertex_, fragment_, color_format, depth_format, VK_PRIMITIVE_TOPOLOGY_POINT_LIST,
                   "points")),
      lines_(context, layout_,
             desc(vertex_, fragment_, color_format, depth_format, VK_PRIMITIVE_TOPOLOGY_LINE_LIST,
                  "lines")) {}

void PointsLinesPass::record(VkCommandBuffer cmd, const GpuScene& scene, VkExtent2D extent) const {
  if (scene.points_and_lines().empty()) return;
  set_viewport(cmd, extent);
  for (const GpuPointsOrLines& p : scene.points_and_lines()) {
    vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS,
                      (p.kind == PrimitiveKind::points ? points_ : lines_).handle());
    gpu::DescriptorPush push;
    push.buffer(VERSOR_POINTS_BINDING_VIEW, scene.view().handle())
        .buffer(VERSOR_POINTS_BINDING_MATERIALS, scene.materials().handle())
        .buffer(VERSOR_POINTS_BINDING_POSITIONS, p.positions.handle())
        .buffer(VERSOR_POINTS_BINDING_COLORS, p.colors.handle())
        .buffer(VERSOR_POINTS_BINDING_NODES, scene.nodes().handle());
    push.push(context_, cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, layout_);
    vkCmdPushConstants(cmd, layout_.handle(), kStages, 0, sizeof(p.constants), &p.constants);
    vkCmdBindIndexBuffer(cmd, p.indices.handle(), 0, VK_INDEX_TYPE_UINT32);
    vkCmdDrawIndexed(cmd, p.index_count, p.instance_count, 0, 0, 0);
  }
}

}  // namespace versor::render
