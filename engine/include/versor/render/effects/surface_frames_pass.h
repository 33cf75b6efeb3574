// Oriented instances on a baked surface (shaders/surface_frames.*.glsl): at a grid of texels of a
// SurfaceBaker bake, the tangent frame drawn as three short sticks (tangent red, bitangent green,
// normal blue), placed and turned by nothing but the two baked texels. Drawn as an overlay of a
// scene frame (ScenePasses::record's `overlay`), depth-tested against the scene.
#pragma once

#include <vulkan/vulkan.h>

#include "versor/gpu/lazy_pipeline.h"
#include "versor/gpu/texture.h"
#include "versor/render/effects/surface_bake.h"
#include "versor/render/resources/gpu_scene.h"

namespace versor::render {

class SurfaceFramesPass {
 public:
  SurfaceFramesPass(gpu::Context& context, VkFormat color_format);

  // Records the sticks at every `texel_step`-th texel of `baked`, each `length` world units long,
  // seen through the camera of `scene`'s last update_frame. Precondition: dynamic rendering has
  // begun on a colour target of the pass's format with a ForwardPass::kDepthFormat depth target.
  void record(VkCommandBuffer cmd, const GpuScene& scene, const BakedSurface& baked,
              uint32_t texel_step, float length, VkExtent2D extent) const;

 private:
  gpu::Program program_;
  gpu::LazyPipeline pipeline_;
  gpu::Sampler texel_sampler_;
};

}  // namespace versor::render
