// Culling on the GPU (shaders/cull.comp.glsl): every candidate of the scene's DrawBatches tested
// against one view's frustum, the kept ones written as that view's indirect draw commands and
// counts, for the passes' vkCmdDrawIndexedIndirectCount.
#pragma once

#include <vulkan/vulkan.h>

#include "versor/gpu/lazy_pipeline.h"
#include "versor/gpu/shader.h"
#include "versor/render/gpu_scene.h"

namespace versor::render {

class CullingPass {
 public:
  explicit CullingPass(gpu::Context& context);

  // Records the culling of `scene`'s candidates for view `view` (DrawBatches::kCameraView, or
  // 1 + a shadow view's index), seen through `view_to_world` and `projection`; its commands and
  // counts are then ready for indirect draws. Outside rendering; after update_frame wrote the
  // nodes. Does nothing when the scene has no candidates.
  void record(VkCommandBuffer cmd, const GpuScene& scene, uint32_t view,
              const Spatial& view_to_world, const vec4& projection) const;

 private:
  gpu::Context& context_;
  gpu::ShaderModule shader_;
  gpu::PipelineLayout layout_;
  gpu::LazyPipeline pipeline_;
};

}  // namespace versor::render
