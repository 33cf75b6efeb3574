// Drawing an emitter's particles (shaders/particles.*.glsl) as oriented quads in the plane of each
// particle's frame, lit by the frame's ambient and forward light slots. Opaque particles
// (opacity 1) write depth; translucent ones blend over the scene without writing it. Recorded as
// an overlay of a frame (ScenePasses::record's `overlay`), after the opaque scene and the blended
// surfaces, in the forward and the deferred path alike.
#pragma once

#include <vulkan/vulkan.h>

#include "versor/gpu/lazy_pipeline.h"
#include "versor/render/effects/surface_particles.h"
#include "versor/render/resources/gpu_scene.h"

namespace versor::render {

class ParticlePass {
 public:
  ParticlePass(gpu::Context& context, VkFormat color_format);

  // Records the draw of every slot of `particles` in `color` (linear RGB) and `opacity`, seen
  // through the camera of `scene`'s last update_frame. Precondition: dynamic rendering has begun
  // on a colour target of the pass's format with a ScenePasses::kDepthFormat depth target, and
  // the particles were stepped (SurfaceParticles::record_until) before it began.
  void record(VkCommandBuffer cmd, const GpuScene& scene, const SurfaceParticles& particles,
              const vec3& color, float opacity, VkExtent2D extent) const;

 private:
  gpu::Program program_;
  gpu::LazyPipeline opaque_, translucent_;
};

}  // namespace versor::render
