#include "versor/render/passes/shadow_pass.h"

#include "versor/gpu/commands.h"
#include "versor/render/passes/draw_bindings.h"
#include "versor/render/passes/draw_loop.h"

namespace versor::render {

namespace {

constexpr VkPipelineStageFlags2 kDepthStages =
    VK_PIPELINE_STAGE_2_EARLY_FRAGMENT_TESTS_BIT | VK_PIPELINE_STAGE_2_LATE_FRAGMENT_TESTS_BIT;
constexpr VkPipelineStageFlags2 kReaders =
    VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT | VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT;

// `masked`: with shadow.frag, which tests the material's alpha.
gpu::GraphicsPipelineDesc shadow_desc(const gpu::Program& program, const char* vertex, bool masked,
                                      const char* name) {
  const gpu::ShaderModule& vertex_shader = program.shader(vertex);
  gpu::GraphicsPipelineDesc desc =
      mesh_pipeline_desc(vertex_shader, vertex_shader, {}, ShadowMaps::kFormat, true, name);
  desc.fragment = masked ? &program.shader("shadow.frag") : nullptr;
  // Reverse-Z: pushing a caster's depth away from the light is a negative bias, most where the
  // surface is steep to the light (the slope term).
  desc.depth_bias_constant = -1.0f;
  desc.depth_bias_slope = -1.0f;
  return desc;
}

}  // namespace

ShadowPass::ShadowPass(gpu::Context& context)
    : quat_(quat_draw_program(context, {"shadow.vert", "shadow.frag"})),
      tbn_(tbn_draw_program(context, {"shadow_tbn.vert", "shadow.frag"})),
      opaque_(quat_, shadow_desc(quat_, "shadow.vert", false, "shadow casters")),
      masked_(quat_, shadow_desc(quat_, "shadow.vert", true, "masked shadow casters")),
      tbn_opaque_(tbn_, shadow_desc(tbn_, "shadow_tbn.vert", false, "shadow casters (reference)")),
      tbn_masked_(tbn_,
                  shadow_desc(tbn_, "shadow_tbn.vert", true, "masked shadow casters (reference)")),
      culling_(context) {}

void ShadowPass::record(VkCommandBuffer cmd, const GpuScene& scene, TangentPath tangents,
                        const Casters& casters) const {
  const ShadowMaps& shadows = scene.shadows();
  const ShadowPlan& plan = shadows.plan();
  if (plan.views.empty()) return;
  const gpu::Image& atlas = shadows.atlas();
  // Each view's casters, culled before the rendering begins (compute cannot run inside it): those
  // in the view whose shadow can fall in the camera's view.
  if (scene.culling())
    for (uint32_t v = 0; v < plan.views.size(); ++v)
      culling_.record(cmd, scene, DrawBatches::shadow_view(v), plan.views[v].light_to_world,
                      plan.views[v].projection, shadows.settings().tile_size, VERSOR_CULL_CASTERS);
  // The previous frame's lit passes read the atlas; its contents are not kept.
  gpu::transition_image(cmd, {atlas.handle(), VK_IMAGE_ASPECT_DEPTH_BIT, VK_IMAGE_LAYOUT_UNDEFINED,
                              VK_IMAGE_LAYOUT_DEPTH_ATTACHMENT_OPTIMAL, kReaders | kDepthStages,
                              VK_ACCESS_2_NONE, kDepthStages,
                              VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_READ_BIT |
                                  VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT});
  VkRenderingAttachmentInfo depth{VK_STRUCTURE_TYPE_RENDERING_ATTACHMENT_INFO};
  depth.imageView = atlas.view();
  depth.imageLayout = VK_IMAGE_LAYOUT_DEPTH_ATTACHMENT_OPTIMAL;
  depth.loadOp = VK_ATTACHMENT_LOAD_OP_CLEAR;
  depth.storeOp = VK_ATTACHMENT_STORE_OP_STORE;
  depth.clearValue.depthStencil = {0.0f, 0};  // reverse-Z: nothing in the way
  const uint32_t size = shadows.settings().atlas_size, tile = shadows.settings().tile_size;
  VkRenderingInfo rendering{VK_STRUCTURE_TYPE_RENDERING_INFO};
  // Only the rows of tiles this frame uses are cleared and drawn.
  const uint32_t per_side = size / tile;
  const uint32_t rows = (uint32_t(plan.views.size()) + per_side - 1) / per_side;
  rendering.renderArea = {{0, 0}, {size, rows * tile}};
  rendering.layerCount = 1;
  rendering.pDepthAttachment = &depth;
  vkCmdBeginRendering(cmd, &rendering);
  const bool quat = tangents == TangentPath::quat;
  const gpu::Program& program = quat ? quat_ : tbn_;
  const VkPipeline opaque = (quat ? opaque_ : tbn_opaque_).handle();
  const VkPipeline masked = (quat ? masked_ : tbn_masked_).handle();
  VkPipeline bound = VK_NULL_HANDLE;
  for (uint32_t v = 0; v < plan.views.size(); ++v) {
    const uint32_t t = plan.views[v].tile;
    const VkRect2D rect{{int32_t(t % per_side * tile), int32_t(t / per_side * tile)}, {tile, tile}};
    const VkViewport viewport{
        float(rect.offset.x), float(rect.offset.y), float(tile), float(tile), 0.0f, 1.0f};
    vkCmdSetViewport(cmd, 0, 1, &viewport);
    vkCmdSetScissor(cmd, 0, 1, &rect);
    // Blended surfaces cast no shadow: the casters are the opaque draws.
    for_each_opaque_draw(scene, [&](const GpuDraw& draw, bool indirect, uint32_t batch) {
      const VkPipeline pipeline = draw.masked ? masked : opaque;
      if (pipeline != bound) {
        program.bind(cmd, pipeline);
        bound = pipeline;
      }
      const VkDescriptorSet textures = scene.material_textures(draw.constants.material_index);
      shader::GpuDrawConstants constants = draw.constants;
      constants.shadow_view = v;
      record_draw(cmd, program, scene, draw,
                  quat ? quat_draw_descriptors(scene, draw, textures, true)
                       : tbn_draw_descriptors(scene, draw, textures, true),
                  constants, indirect, batch, DrawBatches::shadow_view(v));
    });
    if (casters) {
      casters(cmd, v);
      bound = VK_NULL_HANDLE;  // the casters bound their own pipeline
    }
  }
  vkCmdEndRendering(cmd);
  gpu::transition_image(
      cmd, {atlas.handle(), VK_IMAGE_ASPECT_DEPTH_BIT, VK_IMAGE_LAYOUT_DEPTH_ATTACHMENT_OPTIMAL,
            VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL, kDepthStages,
            VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT, kReaders,
            VK_ACCESS_2_SHADER_SAMPLED_READ_BIT});
}

}  // namespace versor::render
