// The forward Phong pass over a GpuScene (shaders/forward.*.glsl): light vectors brought into
// tangent space per vertex for up to VERSOR_FORWARD_MAX_LIGHTS lights (a one-light build for one),
// the interpolated frame and the whole light list per fragment for more (forward_many.frag.glsl).
#pragma once

#include <vulkan/vulkan.h>

#include "versor/gpu/pipeline.h"
#include "versor/gpu/shader.h"
#include "versor/render/gpu_scene.h"
#include "versor/render/shadowed_pipeline.h"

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
  gpu::Context& context_;
  gpu::ShaderModule vertex_, fragment_;                // all light slots
  gpu::ShaderModule vertex_1light_, fragment_1light_;  // one light slot
  gpu::ShaderModule vertex_many_, fragment_many_;      // the light list, per fragment
  gpu::PipelineLayout layout_;
  ShadowedPipeline culled_;        // back faces culled
  ShadowedPipeline double_sided_;  // glTF doubleSided materials
  ShadowedPipeline culled_1light_;
  ShadowedPipeline double_sided_1light_;
  ShadowedPipeline culled_many_;
  ShadowedPipeline double_sided_many_;
};

}  // namespace versor::render
