// One particle emitter on the GPU: an instance's surface baked (LiveSurface) and the particles of
// ParticleSettings stepped in compute at the settings' fixed time step (shaders/particles_emit and
// particles_step.comp.glsl; the CPU twin is engine/scene/particle_simulation.h). Stepping to a time
// runs every step up to it, so a picture at time T is the same every run. A skinned or morphed
// instance is baked again before each run of steps, from its current pose, so that particles leave
// the surface where it is.
#pragma once

#include <vulkan/vulkan.h>

#include "versor/gpu/buffer.h"
#include "versor/gpu/lazy_pipeline.h"
#include "versor/gpu/shader.h"
#include "versor/render/resources/gpu_scene.h"
#include "versor/render/effects/live_surface.h"
#include "versor/scene/particle_simulation.h"

namespace versor::render {

class SurfaceParticles {
 public:
  // Bakes instance `instance` of `scene` at `bake_extent` over its mesh's UV range and waits.
  // `scene` must outlive this object (a deforming instance is baked again from it); for a
  // skinned or morphed instance its update_frame must have written a pose first.
  // Throws versor::Error naming the scene and the instance when the instance does not exist, its
  // mesh has no TEXCOORD_0 (nothing to bake), its bake covers no texel, or the capacity is 0.
  SurfaceParticles(gpu::Context& context, const GpuScene& scene, const Scene& source,
                   uint32_t instance, const ParticleSettings& settings,
                   VkExtent2D bake_extent = {512, 512});

  // Records the steps that bring the simulation to `time` seconds after it started (none when it
  // is there or past it; a simulation never runs backwards). The particle buffer is then ready
  // for compute and vertex stages. For a skinned or morphed instance, precondition: the scene's
  // update_frame wrote this frame's pose (bones, weights).
  void record_until(VkCommandBuffer cmd, float time);

  const gpu::Buffer& particles() const { return particles_; }
  const ParticleSettings& settings() const { return settings_; }
  const BakedSurface& baked() const { return surface_.baked(); }
  const AreaDistribution& distribution() const { return surface_.distribution(); }
  uint64_t steps() const { return steps_; }
  bool follows_pose() const { return surface_.follows_pose(); }

 private:
  gpu::Context& context_;
  ParticleSettings settings_;
  LiveSurface surface_;
  gpu::Buffer particles_;
  gpu::ShaderModule emit_shader_, step_shader_;
  gpu::PipelineLayout layout_;
  gpu::LazyPipeline emit_, step_;
  uint64_t steps_ = 0;
};

}  // namespace versor::render
