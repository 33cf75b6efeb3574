// Builds a DepthPyramid from a depth target (shaders/depth_pyramid.comp.glsl): level 0 copied from
// the depth, each further level the farthest depth of the texels below it, one dispatch a level.
#pragma once

#include <vulkan/vulkan.h>

#include "versor/gpu/lazy_pipeline.h"
#include "versor/render/resources/depth_pyramid.h"

namespace versor::render {

class DepthPyramidPass {
 public:
  explicit DepthPyramidPass(gpu::Context& context);

  // Records the build. Preconditions: outside rendering; `depth` (a view of a depth target of the
  // pyramid's size) is in SHADER_READ_ONLY_OPTIMAL with its writes made visible to compute
  // shaders. Afterwards the pyramid is ready for compute shaders to read (GENERAL layout).
  void record(VkCommandBuffer cmd, VkImageView depth, const DepthPyramid& pyramid) const;

 private:
  gpu::Program program_;
  gpu::LazyPipeline pipeline_;
};

}  // namespace versor::render
