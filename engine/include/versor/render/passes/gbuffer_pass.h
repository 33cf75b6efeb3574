// The deferred pipeline's geometry pass: draws every mesh of a GpuScene into the G-buffer of the
// chosen variant (shaders/gbuffer*.glsl).
#pragma once

#include <vulkan/vulkan.h>

#include "versor/gpu/lazy_pipeline.h"
#include "versor/gpu/shader.h"
#include "versor/render/resources/gpu_scene.h"
#include "versor/render/frame/render_paths.h"

namespace versor::render {

class GBufferPass {
 public:
  // Throws versor::Error when a shader is missing or a pipeline cannot be created.
  explicit GBufferPass(gpu::Context& context);

  // Records every opaque draw in `view` (as ForwardPass::record). Precondition: dynamic rendering
  // has begun on GBuffer::targets(tangents) and a ForwardPass::kDepthFormat depth target cleared to 0.
  void record(VkCommandBuffer cmd, const GpuScene& scene, VkExtent2D extent, TangentPath tangents,
              uint32_t view = DrawBatches::kCameraView) const;

 private:
  gpu::Context& context_;
  gpu::ShaderModule quat_vertex_, quat_fragment_;
  gpu::ShaderModule tbn_vertex_, tbn_fragment_;
  gpu::PipelineLayout quat_layout_, tbn_layout_;
  gpu::LazyPipeline quat_culled_, quat_double_sided_;
  gpu::LazyPipeline tbn_culled_, tbn_double_sided_;
};

}  // namespace versor::render
