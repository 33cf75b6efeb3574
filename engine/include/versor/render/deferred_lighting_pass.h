// The deferred pipeline's lighting pass: one compute dispatch over VERSOR_TILE_SIZE tiles that
// culls the scene's lights per tile and shades each pixel from the G-buffer with the same Phong
// model as the forward passes (shaders/deferred_tiles.glsl, deferred_lighting*.comp.glsl).
#pragma once

#include <vulkan/vulkan.h>

#include "versor/gpu/pipeline.h"
#include "versor/gpu/shader.h"
#include "versor/gpu/texture.h"
#include "versor/render/frame_kind.h"
#include "versor/render/gbuffer.h"
#include "versor/render/gpu_scene.h"

namespace versor::render {

class DeferredLightingPass {
 public:
  // Throws versor::Error when a shader is missing or a pipeline cannot be created.
  explicit DeferredLightingPass(gpu::Context& context);

  // Records the dispatch. Preconditions: the G-buffer targets of `kind` and `depth` are in
  // SHADER_READ_ONLY_OPTIMAL, gbuffer.lit() in GENERAL, their writes visible to compute shaders.
  void record(VkCommandBuffer cmd, const GpuScene& scene, const GBuffer& gbuffer, VkImageView depth,
              FrameKind kind) const;

 private:
  gpu::Context& context_;
  gpu::ShaderModule quat_shader_, tbn_shader_;
  gpu::PipelineLayout layout_;
  gpu::Pipeline quat_, tbn_;
  gpu::Sampler texel_sampler_;  // nearest, for texelFetch
};

}  // namespace versor::render
