// The deferred pipeline's lighting: a compute dispatch that culls the scene's lights per
// VERSOR_TILE_SIZE tile (shaders/deferred_tiles.comp.glsl), then one that shades each pixel from
// the G-buffer with its tile's lights and the forward passes' Phong model
// (deferred_lighting*.comp.glsl).
#pragma once

#include <vulkan/vulkan.h>

#include "versor/gpu/lazy_pipeline.h"
#include "versor/gpu/texture.h"
#include "versor/render/frame/render_paths.h"
#include "versor/render/passes/shadowed_pipeline.h"
#include "versor/render/resources/gbuffer.h"
#include "versor/render/resources/gpu_scene.h"

namespace versor::render {

class DeferredLightingPass {
 public:
  // Throws versor::Error when a shader is missing or a pipeline cannot be created.
  explicit DeferredLightingPass(gpu::Context& context);

  // Records the dispatch. Preconditions: the G-buffer targets of `tangents` and `depth` are in
  // SHADER_READ_ONLY_OPTIMAL, gbuffer.lit() in GENERAL, their writes visible to compute shaders.
  void record(VkCommandBuffer cmd, const GpuScene& scene, const GBuffer& gbuffer, VkImageView depth,
              TangentPath tangents) const;

 private:
  gpu::Program program_;  // the tile culling and both lighting variants
  gpu::LazyPipeline cull_;
  ShadowedPipeline quat_, tbn_;
  gpu::Sampler texel_sampler_;  // nearest, for texelFetch
};

}  // namespace versor::render
