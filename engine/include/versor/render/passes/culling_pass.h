// Culling on the GPU (shaders/cull.comp.glsl): every candidate of the scene's DrawBatches tested
// against one view's frustum (and for the camera, against a depth pyramid), the kept ones written
// as that view's indirect draw commands and counts, for the passes' vkCmdDrawIndexedIndirectCount.
#pragma once

#include <vulkan/vulkan.h>

#include "shared/culling.h"
#include "versor/gpu/lazy_pipeline.h"
#include "versor/render/resources/depth_pyramid.h"
#include "versor/render/resources/gpu_scene.h"

namespace versor::render {

class CullingPass {
 public:
  explicit CullingPass(gpu::Context& context);

  // Records the culling of `scene`'s candidates for view `view` (a DrawBatches view), seen
  // through `view_to_world` and `projection`; its commands and counts are then ready for
  // indirect draws. `mode`: VERSOR_CULL_FRUSTUM, or for the camera's two occlusion phases
  // VERSOR_CULL_EARLY (into kCameraView) and VERSOR_CULL_LATE (into kCameraLateView, testing
  // against `pyramid`, built from the early phase's depth). Outside rendering; after
  // update_frame wrote the nodes. `target_height`: the view's height in pixels (or texels), for
  // choosing levels of detail by their projected error (ViewOptions::lod_error_pixels). Does
  // nothing when the scene has no candidates.
  // Records keeping nothing in view `view` this frame (its counts set to 0): the camera's late
  // region on a frame without occlusion, so that what it holds is this frame's. Outside
  // rendering.
  void clear(VkCommandBuffer cmd, const GpuScene& scene, uint32_t view) const;
  void record(VkCommandBuffer cmd, const GpuScene& scene, uint32_t view,
              const Spatial& view_to_world, const vec4& projection, uint32_t target_height,
              uint32_t mode = VERSOR_CULL_FRUSTUM, const DepthPyramid* pyramid = nullptr) const;

 private:
  gpu::Program program_;
  gpu::LazyPipeline pipeline_;
  DepthPyramid stand_in_;  // bound where no pyramid is read (1 x 1, GENERAL)
};

}  // namespace versor::render
