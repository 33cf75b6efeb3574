#include "versor/render/passes/points_lines_pass.h"

#include "shared/points_lines.h"
#include "versor/gpu/binding_list.h"
#include "versor/render/passes/draw_bindings.h"

namespace versor::render {

namespace {

gpu::GraphicsPipelineDesc desc(const gpu::Program& program, VkFormat color_format,
                               VkFormat depth_format, VkPrimitiveTopology topology,
                               const char* name) {
  gpu::GraphicsPipelineDesc d =
      mesh_pipeline_desc(program.shader("points_lines.vert"), program.shader("points_lines.frag"),
                         {color_format}, depth_format, true, name);
  d.topology = topology;
  return d;
}

}  // namespace

PointsLinesPass::PointsLinesPass(gpu::Context& context, VkFormat color_format,
                                 VkFormat depth_format)
    : program_(gpu::Program::graphics(context, VERSOR_GPU_BINDINGS(VERSOR_POINTS_BINDINGS),
                                      sizeof(shader::GpuPointsConstants),
                                      {"points_lines.vert", "points_lines.frag"})),
      points_(program_, desc(program_, color_format, depth_format, VK_PRIMITIVE_TOPOLOGY_POINT_LIST,
                             "points")),
      lines_(program_,
             desc(program_, color_format, depth_format, VK_PRIMITIVE_TOPOLOGY_LINE_LIST, "lines")) {
}

void PointsLinesPass::record(VkCommandBuffer cmd, const GpuScene& scene, VkExtent2D extent) const {
  if (scene.points_and_lines().empty()) return;
  set_viewport(cmd, extent);
  for (const GpuPointsOrLines& p : scene.points_and_lines()) {
    program_.bind(cmd, (p.kind == PrimitiveKind::points ? points_ : lines_).handle());
    gpu::DescriptorPush push;
    push.buffer(VERSOR_POINTS_BINDING_VIEW, scene.view().handle())
        .buffer(VERSOR_POINTS_BINDING_MATERIALS, scene.materials().handle())
        .buffer(VERSOR_POINTS_BINDING_POSITIONS, p.positions.handle())
        .buffer(VERSOR_POINTS_BINDING_COLORS, p.colors.handle())
        .buffer(VERSOR_POINTS_BINDING_NODES, scene.nodes().handle());
    program_.push(cmd, push);
    program_.push_constants(cmd, p.constants);
    vkCmdBindIndexBuffer(cmd, p.indices.handle(), 0, VK_INDEX_TYPE_UINT32);
    vkCmdDrawIndexed(cmd, p.index_count, p.instance_count, 0, 0, 0);
  }
}

}  // namespace versor::render
