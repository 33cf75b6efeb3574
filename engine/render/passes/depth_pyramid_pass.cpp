#include "versor/render/passes/depth_pyramid_pass.h"

#include "shared/depth_pyramid.h"
#include "versor/gpu/binding_list.h"
#include "versor/gpu/commands.h"

namespace versor::render {

namespace {

constexpr VkPipelineStageFlags2 kComputeStage = VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT;

}  // namespace

DepthPyramidPass::DepthPyramidPass(gpu::Context& context)
    : program_(gpu::Program::compute(context, VERSOR_GPU_BINDINGS(VERSOR_PYRAMID_BINDINGS),
                                     sizeof(shader::GpuPyramidLevel), {"depth_pyramid.comp"})),
      pipeline_(program_, "depth_pyramid.comp", "depth pyramid") {}

void DepthPyramidPass::record(VkCommandBuffer cmd, VkImageView depth,
                              const DepthPyramid& pyramid) const {
  // The previous frame's culling read the pyramid; its contents are rewritten whole.
  gpu::transition_image(
      cmd, {pyramid.image().handle(), VK_IMAGE_ASPECT_COLOR_BIT, VK_IMAGE_LAYOUT_UNDEFINED,
            VK_IMAGE_LAYOUT_GENERAL, kComputeStage, VK_ACCESS_2_NONE, kComputeStage,
            VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT});
  program_.bind(cmd, pipeline_.handle());
  VkExtent2D below = pyramid.extent();
  for (uint32_t level = 0; level < pyramid.levels(); ++level) {
    const VkExtent2D size = pyramid.level_extent(level);
    gpu::DescriptorPush push;
    if (level == 0)
      push.image(VERSOR_PYRAMID_BINDING_SOURCE, depth, pyramid.sampler());
    else
      push.image(VERSOR_PYRAMID_BINDING_SOURCE, pyramid.image().level_view(level - 1),
                 pyramid.sampler(), VK_IMAGE_LAYOUT_GENERAL);
    push.storage_image(VERSOR_PYRAMID_BINDING_LEVEL, pyramid.image().level_view(level));
    program_.push(cmd, push);
    const shader::GpuPyramidLevel constants{
        glm::uvec4(below.width, below.height, size.width, size.height)};
    program_.push_constants(cmd, constants);
    vkCmdDispatch(cmd, (size.width + VERSOR_PYRAMID_GROUP - 1) / VERSOR_PYRAMID_GROUP,
                  (size.height + VERSOR_PYRAMID_GROUP - 1) / VERSOR_PYRAMID_GROUP, 1);
    // The next level (and the culling pass) reads what this one wrote.
    gpu::memory_barrier(cmd, kComputeStage, VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT, kComputeStage,
                        VK_ACCESS_2_SHADER_SAMPLED_READ_BIT | VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT);
    below = size;
  }
}

}  // namespace versor::render
