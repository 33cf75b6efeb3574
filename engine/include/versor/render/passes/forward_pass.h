// The forward pass over a GpuScene: with one light, the light and view vectors brought into
// tangent space per vertex (the chapter's direct Phong path, forward.*.glsl: nothing to rebuild
// per fragment); with more, the interpolated frame brings the normal-map texel into world space
// once per fragment and the whole light list is shaded there (forward_many.frag.glsl), which
// costs less than one interpolated tangent-space vector per light from two lights on
// (docs/PERFORMANCE.md).
#pragma once

#include <vulkan/vulkan.h>

#include "versor/gpu/program.h"
#include "versor/render/passes/shadowed_pipeline.h"
#include "versor/render/resources/gpu_scene.h"

namespace versor::render {

class ForwardPass {
 public:
  static constexpr VkFormat kDepthFormat = VK_FORMAT_D32_SFLOAT;

  // Throws versor::Error when a shader is missing or the pipeline cannot be created.
  ForwardPass(gpu::Context& context, VkFormat color_format);

  // Records every opaque draw of `scene` in `view` (see record_draws: the camera's early or late
  // occlusion phase). Precondition: dynamic rendering has begun on a colour target of the pass's
  // format and a kDepthFormat depth target cleared to 0 (reverse-Z).
  void record(VkCommandBuffer cmd, const GpuScene& scene, VkExtent2D extent,
              uint32_t view = DrawBatches::kCameraView) const;

 private:
  // The shaders of one light slot (forward.*) and of the light list, per fragment.
  gpu::Program program_;
  ShadowedPipeline culled_1light_;        // back faces culled
  ShadowedPipeline double_sided_1light_;  // glTF doubleSided materials
  ShadowedPipeline culled_many_;
  ShadowedPipeline double_sided_many_;
};

}  // namespace versor::render
