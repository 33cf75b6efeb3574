// The shadow pass (shaders/shadow.*.glsl): every opaque caster into every shadow view of the
// frame, each view into its tile of the scene's atlas (ShadowMaps), with slope-scaled depth bias.
// When the frame culls, each view draws only the casters its own frustum keeps (CullingPass into
// the view's region of the DrawBatches), one indirect draw per batch.
// Blended materials cast no shadow; alpha-masked ones cut theirs; every face casts (culling
// none), so double-sided and open meshes shadow as they are drawn. The quaternion frame tangents
// casts through spatials (shadow.vert), the reference tangents through matrices (shadow_tbn.vert),
// each from its own skinning pass's outputs.
#pragma once

#include <vulkan/vulkan.h>

#include <functional>

#include "versor/gpu/lazy_pipeline.h"
#include "versor/render/frame/render_paths.h"
#include "versor/render/passes/culling_pass.h"
#include "versor/render/resources/gpu_scene.h"

namespace versor::render {

class ShadowPass {
 public:
  // Casters other than the scene's meshes (fur): recorded once for each shadow view `view` of
  // the frame's plan, inside the pass's rendering with the view's tile as viewport and scissor;
  // they bind their own pipeline (of ShadowMaps::kFormat, no colour).
  using Casters = std::function<void(VkCommandBuffer cmd, uint32_t view)>;

  ShadowPass(gpu::Context& context);

  // Renders the atlas and leaves it ready for the lit passes' fragment and compute stages; does
  // nothing when the frame has no shadow views. Run after the morph and skinning passes.
  void record(VkCommandBuffer cmd, const GpuScene& scene, TangentPath tangents,
              const Casters& casters = {}) const;

 private:
  gpu::Program quat_, tbn_;  // each vertex path's caster shaders, with shadow.frag
  // Opaque casters need no fragment stage; alpha-masked ones test their alpha in one.
  gpu::LazyPipeline opaque_, masked_, tbn_opaque_, tbn_masked_;
  CullingPass culling_;  // the casters each view can see, when the frame culls
};

}  // namespace versor::render
