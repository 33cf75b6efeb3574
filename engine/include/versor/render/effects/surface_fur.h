// Fur on the GPU: strands grown on an instance's baked surface (LiveSurface; where and how each
// grows from grow_strands, engine/scene/fur_simulation.h) and simulated in compute at the
// settings' fixed time step (shaders/fur_step.comp.glsl; the CPU twin is FurSimulation). Stepping
// to a time runs every step up to it, so a picture at time T is the same every run. A skinned or
// morphed instance is baked again before each run of steps, from its current pose, so that the
// roots stay on the surface and the rest shapes turn with it.
#pragma once

#include <vulkan/vulkan.h>

#include "versor/gpu/buffer.h"
#include "versor/gpu/lazy_pipeline.h"
#include "versor/gpu/shader.h"
#include "versor/render/resources/gpu_scene.h"
#include "versor/render/effects/live_surface.h"
#include "versor/scene/fur_simulation.h"

namespace versor::render {

class SurfaceFur {
 public:
  // Bakes instance `instance` of `scene` at `bake_extent`, grows the strands into their rest
  // shapes and waits; tells `scene` that the instance's casters reach a strand's length beyond
  // its bounds (GpuScene::reach_casters), so that the shadow views hold the fur. `scene` must
  // outlive this object; for a skinned or morphed instance its update_frame must have written a
  // pose first. Throws versor::Error naming the scene and the
  // instance for what LiveSurface refuses, and for settings out of range (no strands, 0 or more
  // than 64 segments, a length that is not positive, a jitter of 1 or more, a stiffness outside
  // 0-1, a time step that is not positive).
  SurfaceFur(gpu::Context& context, GpuScene& scene, const Scene& source, uint32_t instance,
             const FurSettings& settings, VkExtent2D bake_extent = {512, 512});

  // Records the steps that bring the simulation to `time` seconds after it started (none when it
  // is there or past it). The points buffer is then ready for compute and vertex stages. For a
  // skinned or morphed instance, precondition: the scene's update_frame wrote this frame's pose.
  void record_until(VkCommandBuffer cmd, float time);

  const gpu::Buffer& points() const { return points_; }  // GpuStrandPoint per point
  const FurSettings& settings() const { return settings_; }
  const std::vector<Strand>& strands() const { return strands_; }
  const BakedSurface& baked() const { return surface_.baked(); }
  const AreaDistribution& distribution() const { return surface_.distribution(); }
  uint64_t steps() const { return steps_; }
  bool follows_pose() const { return surface_.follows_pose(); }

 private:
  void record_step(VkCommandBuffer cmd, uint32_t mode) const;

  gpu::Context& context_;
  FurSettings settings_;
  LiveSurface surface_;
  std::vector<Strand> strands_;
  gpu::Buffer strand_buffer_, points_;
  gpu::ShaderModule shader_;
  gpu::PipelineLayout layout_;
  gpu::LazyPipeline pipeline_;
  uint64_t steps_ = 0;
};

}  // namespace versor::render
