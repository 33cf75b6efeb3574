// The reference forward pass (`--frame tbn`): NORMAL/TANGENT attributes and GLM matrices, the way
// most engines light, kept apart from the quaternion code so that it can serve as the oracle and
// the baseline of the quaternion pass (shaders/forward_tbn.*.glsl).
#pragma once

#include <vulkan/vulkan.h>

#include "versor/gpu/program.h"
#include "versor/render/passes/shadowed_pipeline.h"
#include "versor/render/resources/gpu_scene.h"

namespace versor::render {

class ForwardTbnPass {
 public:
  ForwardTbnPass(gpu::Context& context, VkFormat color_format, VkFormat depth_format);

  // Same preconditions as ForwardPass::record.
  void record(VkCommandBuffer cmd, const GpuScene& scene, VkExtent2D extent,
              uint32_t view = DrawBatches::kCameraView) const;

 private:
  gpu::Program program_;
  ShadowedPipeline culled_;
  ShadowedPipeline double_sided_;
};

}  // namespace versor::render
