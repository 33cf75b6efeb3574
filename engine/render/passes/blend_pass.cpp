#include "versor/render/passes/blend_pass.h"

#include "versor/render/passes/draw_bindings.h"

namespace versor::render {

namespace {

gpu::GraphicsPipelineDesc blend_desc(const gpu::ShaderModule& vertex,
                                     const gpu::ShaderModule& fragment, VkFormat color_format,
                                     VkFormat depth_format, VkCullModeFlags cull,
                                     const char* name) {
  gpu::GraphicsPipelineDesc desc =
      mesh_pipeline_desc(vertex, fragment, {color_format}, depth_format, false, name);
  desc.cull_mode = cull;
  desc.blend = true;
  desc.depth_write = false;
  return desc;
}

}  // namespace

BlendPass::BlendPass(gpu::Context& context, VkFormat color_format, VkFormat depth_format)
    : context_(context),
      quat_vertex_(context, "surface_frame.vert"),
      quat_fragment_(context, "forward_many.frag"),
      tbn_vertex_(context, "forward_tbn.vert"),
      tbn_fragment_(context, "forward_tbn.frag"),
      quat_layout_(make_quat_draw_layout(context)),
      tbn_layout_(make_tbn_draw_layout(context)),
      quat_front_(context, quat_layout_,
                  blend_desc(quat_vertex_, quat_fragment_, color_format, depth_format,
                             VK_CULL_MODE_BACK_BIT, "blended")),
      quat_back_(context, quat_layout_,
                 blend_desc(quat_vertex_, quat_fragment_, color_format, depth_format,
                            VK_CULL_MODE_FRONT_BIT, "blended, back faces")),
      tbn_front_(context, tbn_layout_,
                 blend_desc(tbn_vertex_, tbn_fragment_, color_format, depth_format,
                            VK_CULL_MODE_BACK_BIT, "blended reference")),
      tbn_back_(context, tbn_layout_,
                blend_desc(tbn_vertex_, tbn_fragment_, color_format, depth_format,
                           VK_CULL_MODE_FRONT_BIT, "blended reference, back faces")) {}

void BlendPass::record(VkCommandBuffer cmd, const GpuScene& scene, VkExtent2D extent,
                       TangentPath tangents) const {
  if (scene.blended_order().empty()) return;
  set_viewport(cmd, extent);
  const bool quat = tangents == TangentPath::quat;
  const gpu::PipelineLayout& layout = quat ? quat_layout_ : tbn_layout_;
  constexpr VkShaderStageFlags stages = VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_FRAGMENT_BIT;
  for (uint32_t index : scene.blended_order()) {
    const GpuDraw& draw = scene.draws()[index];
    const GpuMesh& mesh = scene.meshes()[draw.mesh];
    const GpuMaterialTextures& textures = scene.material_textures()[draw.constants.material_index];
    (quat ? quat_draw_descriptors(scene, draw, textures)
          : tbn_draw_descriptors(scene, draw, textures))
        .push(context_, cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, layout);
    vkCmdPushConstants(cmd, layout.handle(), stages, 0, sizeof(draw.constants), &draw.constants);
    vkCmdBindIndexBuffer(cmd, mesh.indices.handle(), 0, mesh.index_type);
    if (draw.double_sided) {
      vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS,
                        (quat ? quat_back_ : tbn_back_).handle(scene));
      vkCmdDrawIndexed(cmd, mesh.index_count, draw.instance_count, 0, 0, 0);
    }
    vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS,
                      (quat ? quat_front_ : tbn_front_).handle(scene));
    vkCmdDrawIndexed(cmd, mesh.index_count, draw.instance_count, 0, 0, 0);
  }
}

}  // namespace versor::render
