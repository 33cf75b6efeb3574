// The deferred pipeline's geometry pass: draws every mesh of a GpuScene into the G-buffer of the
// chosen variant (shaders/gbuffer*.glsl).
#pragma once

#include <vulkan/vulkan.h>

#include "versor/gpu/lazy_pipeline.h"
#include "versor/render/frame/render_paths.h"
#include "versor/render/resources/gpu_scene.h"

namespace versor::render {

class GBufferPass {
 public:
  // Throws versor::Error when a shader is missing or a pipeline cannot be created.
  explicit GBufferPass(gpu::Context& context);

  // Records every opaque draw in `view` (as ForwardPass::record). Precondition: dynamic rendering
  // has begun on GBuffer::targets(tangents) and a ForwardPass::kDepthFormat depth target cleared to
  // 0.
  void record(VkCommandBuffer cmd, const GpuScene& scene, VkExtent2D extent, TangentPath tangents,
              uint32_t view = DrawBatches::kCameraView) const;

 private:
  gpu::Program quat_, tbn_;  // each vertex path's G-buffer shaders
  gpu::LazyPipeline quat_culled_, quat_double_sided_;
  gpu::LazyPipeline tbn_culled_, tbn_double_sided_;
};

}  // namespace versor::render
