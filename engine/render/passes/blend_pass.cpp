#include "versor/render/passes/blend_pass.h"

#include "versor/render/passes/draw_bindings.h"

namespace versor::render {

namespace {

// The quaternion path's shaders (surface_frame.vert, forward_many.frag) or the reference path's.
gpu::GraphicsPipelineDesc blend_desc(const gpu::Program& program, TangentPath tangents,
                                     VkFormat color_format, VkFormat depth_format,
                                     VkCullModeFlags cull, const char* name) {
  const bool quat = tangents == TangentPath::quat;
  gpu::GraphicsPipelineDesc desc =
      mesh_pipeline_desc(program.shader(quat ? "surface_frame.vert" : "forward_tbn.vert"),
                         program.shader(quat ? "forward_many.frag" : "forward_tbn.frag"),
                         {color_format}, depth_format, false, name);
  desc.cull_mode = cull;
  desc.blend = true;
  desc.depth_write = false;
  return desc;
}

}  // namespace

BlendPass::BlendPass(gpu::Context& context, VkFormat color_format, VkFormat depth_format)
    : quat_(quat_draw_program(context, {"surface_frame.vert", "forward_many.frag"})),
      tbn_(tbn_draw_program(context, {"forward_tbn.vert", "forward_tbn.frag"})),
      quat_front_(quat_, blend_desc(quat_, TangentPath::quat, color_format, depth_format,
                                    VK_CULL_MODE_BACK_BIT, "blended")),
      quat_back_(quat_, blend_desc(quat_, TangentPath::quat, color_format, depth_format,
                                   VK_CULL_MODE_FRONT_BIT, "blended, back faces")),
      tbn_front_(tbn_, blend_desc(tbn_, TangentPath::tbn, color_format, depth_format,
                                  VK_CULL_MODE_BACK_BIT, "blended reference")),
      tbn_back_(tbn_, blend_desc(tbn_, TangentPath::tbn, color_format, depth_format,
                                 VK_CULL_MODE_FRONT_BIT, "blended reference, back faces")) {}

void BlendPass::record(VkCommandBuffer cmd, const GpuScene& scene, VkExtent2D extent,
                       TangentPath tangents, const TransmissionSource* transmission) const {
  if (scene.blended_order().empty()) return;
  set_viewport(cmd, extent);
  const bool quat = tangents == TangentPath::quat;
  const gpu::Program& program = quat ? quat_ : tbn_;
  for (uint32_t index : scene.blended_order()) {
    const GpuDraw& draw = scene.draws()[index];
    const GpuMesh& mesh = scene.meshes()[draw.mesh];
    const VkDescriptorSet textures = scene.material_textures(draw.constants.material_index);
    program.push(cmd, quat ? quat_draw_descriptors(scene, draw, textures, false, transmission)
                           : tbn_draw_descriptors(scene, draw, textures, false, transmission));
    program.push_constants(cmd, draw.constants);
    vkCmdBindIndexBuffer(cmd, mesh.indices.handle(), 0, mesh.index_type);
    if (draw.double_sided) {
      program.bind(cmd, (quat ? quat_back_ : tbn_back_).handle(scene));
      vkCmdDrawIndexed(cmd, mesh.index_count, draw.instance_count, 0, 0, 0);
    }
    program.bind(cmd, (quat ? quat_front_ : tbn_front_).handle(scene));
    vkCmdDrawIndexed(cmd, mesh.index_count, draw.instance_count, 0, 0, 0);
  }
}

}  // namespace versor::render
