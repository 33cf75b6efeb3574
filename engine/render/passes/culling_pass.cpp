#include "versor/render/passes/culling_pass.h"

#include "shared/culling.h"
#include "versor/gpu/binding_list.h"
#include "versor/gpu/commands.h"
#include "versor/render/resources/view_uniforms.h"

namespace versor::render {

CullingPass::CullingPass(gpu::Context& context)
    : program_(gpu::Program::compute(context, VERSOR_GPU_BINDINGS(VERSOR_CULL_BINDINGS),
                                     sizeof(shader::GpuCullView), {"cull.comp"})),
      pipeline_(program_, "cull.comp", "culling"),
      stand_in_(context, {1, 1}) {
  gpu::submit_and_wait(context, "preparing the culling pass", [&](VkCommandBuffer cmd) {
    gpu::transition_image(
        cmd, {stand_in_.image().handle(), VK_IMAGE_ASPECT_COLOR_BIT, VK_IMAGE_LAYOUT_UNDEFINED,
              VK_IMAGE_LAYOUT_GENERAL, VK_PIPELINE_STAGE_2_NONE, VK_ACCESS_2_NONE,
              VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT, VK_ACCESS_2_NONE});
  });
}

void CullingPass::clear(VkCommandBuffer cmd, const GpuScene& scene, uint32_t view) const {
  const DrawBatches& b = scene.batches();
  if (b.candidates() == 0) return;
  gpu::memory_barrier(cmd, VK_PIPELINE_STAGE_2_DRAW_INDIRECT_BIT | VK_PIPELINE_STAGE_2_COPY_BIT,
                      VK_ACCESS_2_INDIRECT_COMMAND_READ_BIT | VK_ACCESS_2_TRANSFER_READ_BIT,
                      VK_PIPELINE_STAGE_2_ALL_TRANSFER_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT);
  vkCmdFillBuffer(cmd, b.counts().handle(), VkDeviceSize(b.first_count(view)) * 4,
                  VkDeviceSize(b.batches().size()) * 4, 0u);
  gpu::memory_barrier(cmd, VK_PIPELINE_STAGE_2_ALL_TRANSFER_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT,
                      VK_PIPELINE_STAGE_2_DRAW_INDIRECT_BIT | VK_PIPELINE_STAGE_2_COPY_BIT |
                          VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT,
                      VK_ACCESS_2_INDIRECT_COMMAND_READ_BIT | VK_ACCESS_2_TRANSFER_READ_BIT |
                          VK_ACCESS_2_SHADER_READ_BIT | VK_ACCESS_2_SHADER_WRITE_BIT);
}

void CullingPass::record(VkCommandBuffer cmd, const GpuScene& scene, uint32_t view,
                         const Spatial& view_to_world, const vec4& projection,
                         uint32_t target_height, uint32_t mode, const DepthPyramid* pyramid) const {
  const DrawBatches& b = scene.batches();
  if (b.candidates() == 0) return;
  const uint32_t batches = uint32_t(b.batches().size());
  // The previous frame's draws read this view's counts and commands; then they start from zero.
  gpu::memory_barrier(cmd, VK_PIPELINE_STAGE_2_DRAW_INDIRECT_BIT,
                      VK_ACCESS_2_INDIRECT_COMMAND_READ_BIT, VK_PIPELINE_STAGE_2_ALL_TRANSFER_BIT,
                      VK_ACCESS_2_TRANSFER_WRITE_BIT);
  vkCmdFillBuffer(cmd, b.counts().handle(), VkDeviceSize(b.first_count(view)) * 4,
                  VkDeviceSize(batches) * 4, 0u);
  // And the visibility an earlier phase (or frame) wrote is read.
  gpu::memory_barrier(cmd,
                      VK_PIPELINE_STAGE_2_ALL_TRANSFER_BIT | VK_PIPELINE_STAGE_2_DRAW_INDIRECT_BIT |
                          VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT,
                      VK_ACCESS_2_TRANSFER_WRITE_BIT | VK_ACCESS_2_INDIRECT_COMMAND_READ_BIT |
                          VK_ACCESS_2_SHADER_WRITE_BIT,
                      VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT,
                      VK_ACCESS_2_SHADER_READ_BIT | VK_ACCESS_2_SHADER_WRITE_BIT);
  program_.bind(cmd, pipeline_.handle());
  gpu::DescriptorPush push;
  push.buffer(VERSOR_CULL_BINDING_NODES, scene.nodes().handle())
      .buffer(VERSOR_CULL_BINDING_CANDIDATES, b.candidate_buffer().handle())
      .buffer(VERSOR_CULL_BINDING_BATCHES, b.batch_buffer().handle())
      .buffer(VERSOR_CULL_BINDING_COMMANDS, b.commands().handle())
      .buffer(VERSOR_CULL_BINDING_COUNTS, b.counts().handle())
      .buffer(VERSOR_CULL_BINDING_VISIBILITY, b.visibility().handle())
      .buffer(VERSOR_CULL_BINDING_CAMERA, scene.view().handle())
      .image(VERSOR_CULL_BINDING_PYRAMID, (pyramid ? *pyramid : stand_in_).image().view(),
             stand_in_.sampler(), VK_IMAGE_LAYOUT_GENERAL);
  program_.push(cmd, push);
  const DepthPyramid& p = pyramid ? *pyramid : stand_in_;
  const shader::GpuCullView constants{
      to_gpu(view_to_world), projection,
      glm::uvec4(b.candidates(), b.first_command(view), b.first_count(view), 0u),
      glm::uvec4(p.extent().width, p.extent().height, p.levels(),
                 // Without a pyramid the occlusion phases are frustum culling.
                 !pyramid && (mode == VERSOR_CULL_EARLY || mode == VERSOR_CULL_LATE)
                     ? VERSOR_CULL_FRUSTUM
                     : mode),
      vec4(projection.y * 0.5f * float(target_height), scene.view_options().lod_error_pixels, 0.0f,
           0.0f)};
  program_.push_constants(cmd, constants);
  vkCmdDispatch(cmd, (b.candidates() + VERSOR_CULL_GROUP - 1) / VERSOR_CULL_GROUP, 1, 1);
  gpu::memory_barrier(cmd, VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT, VK_ACCESS_2_SHADER_WRITE_BIT,
                      VK_PIPELINE_STAGE_2_DRAW_INDIRECT_BIT | VK_PIPELINE_STAGE_2_COPY_BIT,
                      VK_ACCESS_2_INDIRECT_COMMAND_READ_BIT | VK_ACCESS_2_TRANSFER_READ_BIT);
}

}  // namespace versor::render
