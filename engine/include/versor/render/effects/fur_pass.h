// Drawing fur (shaders/fur.*.glsl): every strand a ribbon along its points, turned to face the
// camera and narrowing to the tip, shaded by Kajiya and Kay's strand model from its tangent, lit
// by the frame's ambient and forward light slots with their shadows. Opaque, depth-writing,
// recorded as an overlay of a frame (ScenePasses::record's overlay) in the forward and the
// deferred path alike; record_shadow casts the same ribbons, facing the light, into a shadow
// view (ShadowPass's extra casters).
#pragma once

#include <vulkan/vulkan.h>

#include "versor/gpu/lazy_pipeline.h"
#include "versor/render/effects/surface_fur.h"
#include "versor/render/resources/gpu_scene.h"

namespace versor::render {

// How fur looks (what it does is FurSettings).
struct FurLook {
  vec3 root_color{0.18f, 0.11f, 0.06f};  // linear RGB
  vec3 tip_color{0.55f, 0.38f, 0.22f};
  float width = 0.004f;     // the ribbon's width at the root, world units
  float tip_width = 0.3f;   // at the tip, as a share of the root's
  float specular = 0.25f;   // the highlight's strength
  float shininess = 48.0f;  // its exponent
};

class FurPass {
 public:
  FurPass(gpu::Context& context, VkFormat color_format);

  // Records the strands of `fur` seen through the camera of `scene`'s last update_frame.
  // Precondition: dynamic rendering has begun on a colour target of the pass's format with a
  // ScenePasses::kDepthFormat depth target; the fur was stepped (SurfaceFur::record_until) and
  // the frame's shadow pass, if any, recorded before it began.
  void record(VkCommandBuffer cmd, const GpuScene& scene, const SurfaceFur& fur,
              const FurLook& look, VkExtent2D extent) const;

  // Records the strands into shadow view `view` of `scene`'s plan. Precondition: inside the
  // shadow pass's rendering, with the view's viewport and scissor set.
  void record_shadow(VkCommandBuffer cmd, const GpuScene& scene, const SurfaceFur& fur,
                     const FurLook& look, uint32_t view) const;

 private:
  void push(VkCommandBuffer cmd, const GpuScene& scene, const SurfaceFur& fur, const FurLook& look,
            uint32_t view, bool shadow_pass) const;

  gpu::Program program_;  // the strands' shaders and their shadow casters' vertex shader
  gpu::LazyPipeline pipeline_, shadow_;
};

}  // namespace versor::render
