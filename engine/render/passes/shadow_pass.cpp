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

gpu::GraphicsPipelineDesc shadow_desc(const gpu::ShaderModule& vertex,
                                      const gpu::ShaderModule* fragment, const char* name) {
  gpu::GraphicsPipelineDesc desc =
      mesh_pipeline_desc(vertex, vertex, {}, ShadowMaps::kFormat, true, name);
  desc.fragment = fragment;
  // Reverse-Z: pushing a caster's depth away from the light is a negative bias, most where the
  // surface is steep to the light (the slope term).
  desc.depth_bias_constant = -1.0f;
  desc.depth_bias_slope = -1.0f;
  return desc;
}

}  // namespace

ShadowPass::ShadowPass(gpu::Context& context)
    : context_(context),
      vertex_(context, "shadow.vert"),
      tbn_vertex_(context, "shadow_tbn.vert"),
      fragment_(context, "shadow.frag"),
      layout_(make_quat_draw_layout(context)),
      tbn_layout_(make_tbn_draw_layout(context)),
      opaque_(context, layout_, shadow_desc(vertex_, nullptr, "shadow casters")),
      masked_(context, layout_, shadow_desc(vertex_, &fragment_, "masked shadow casters")),
      tbn_opaque_(context, tbn_layout_,
                  shadow_desc(tbn_vertex_, nullptr, "shadow casters (reference)")),
      tbn_masked_(context, tbn_layout_,
                  shadow_desc(tbn_vertex_, &fragment_, "masked shadow casters (reference)")),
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
                      plan.views[v].projection, shadows.settings().tile_size,
                      VERSOR_CULL_CASTERS);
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
  const gpu::PipelineLayout& layout = quat ? layout_ : tbn_layout_;
  const VkPipeline opaque = (quat ? opaque_ : tbn_opaque_).handle();
  const VkPipeline masked = (quat ? masked_ : tbn_masked_).handle();
  VkPipeline bound = VK_NULL_HANDLE;
  constexpr VkShaderStageFlags stages = VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_FRAGMENT_BIT;
  for (uint32_t v = 0; v < plan.views.size(); ++v) {
    const uint32_t t = plan.views[v].tile;
    const VkRect2D rect{{int32_t(t % per_side * tile), int32_t(t / per_side * tile)}, {tile, tile}};
    const VkViewport viewport{
        float(rect.offset.x), float(rect.offset.y), float(tile), float(tile), 0.0f, 1.0f};
    vkCmdSetViewport(cmd, 0, 1, &viewport);
    vkCmdSetScissor(cmd, 0, 1, &rect);
    const auto record_caster = [&](const GpuDraw& draw, bool indirect, uint32_t batch) {
      const VkPipeline pipeline = draw.masked ? masked : opaque;
      if (pipeline != bound) {
        vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, pipeline);
        bound = pipeline;
      }
      const GpuMesh& mesh = scene.meshes()[draw.mesh];
      const GpuMaterialTextures& textures =
          scene.material_textures()[draw.constants.material_index];
      (quat ? quat_draw_descriptors(scene, draw, textures, true)
            : tbn_draw_descriptors(scene, draw, textures, true))
          .push(context_, cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, layout);
      shader::GpuDrawConstants constants = draw.constants;
      constants.shadow_view = v;
      if (indirect) constants.node_index = 0;  // the commands' first instance is the node slot
      vkCmdPushConstants(cmd, layout.handle(), stages, 0, sizeof(constants), &constants);
      vkCmdBindIndexBuffer(cmd, mesh.indices.handle(), 0, mesh.index_type);
      if (indirect)
        record_batch(cmd, scene.batches(), batch, DrawBatches::shadow_view(v));
      else
        vkCmdDrawIndexed(cmd, mesh.index_count, draw.instance_count, 0, 0, 0);
    };
    if (scene.culling()) {
      const DrawBatches& batches = scene.batches();
      for (uint32_t b = 0; b < batches.batches().size(); ++b)
        record_caster(batches.draw_of(scene.draws(), b), true, b);
    } else {
      for (const GpuDraw& draw : scene.draws())
        if (!draw.blended) record_caster(draw, false, 0);  // blended surfaces cast no shadow
    }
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
