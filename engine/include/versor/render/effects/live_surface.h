// The baked surface that emitters and fur read (docs/particles-and-fur.md): an instance's
// TEXCOORD_0 bake, its area distribution on the CPU and the device, and, for a skinned or morphed
// instance, a bake of the current pose recorded again on request (its own morph and skinning
// dispatches, then SurfaceBaker::record into the same images). The area table stays the first
// bake's, so that a texel keeps its index and its share of the surface while the mesh moves.
#pragma once

#include <string>

#include "versor/gpu/texture.h"
#include "versor/render/resources/gpu_scene.h"
#include "versor/render/passes/morph_pass.h"
#include "versor/render/passes/skinning_pass.h"
#include "versor/render/effects/surface_bake.h"
#include "versor/render/effects/surface_sampler.h"

namespace versor::render {

class LiveSurface {
 public:
  // Bakes instance `instance` of `scene` at `extent` over its mesh's UV range and waits; `what`
  // names the user in messages ("particles", "fur"). `scene` must outlive this object; for a
  // skinned or morphed instance its update_frame must have written a pose first. Throws
  // versor::Error naming the scene and the instance when the instance does not exist, its mesh
  // has no TEXCOORD_0 or its bake covers no texel.
  LiveSurface(gpu::Context& context, const GpuScene& scene, const Scene& source, uint32_t instance,
              const std::string& what, VkExtent2D extent = {512, 512});

  // The bake copied back to the CPU (waits for the GPU).
  BakedTexels read_back() const { return baker_.read_back(baked_); }

  // For a deforming instance, records the bake of the pose the scene's update_frame wrote last;
  // nothing for a rigid one. After it the bake is ready for compute reads.
  void record_pose(VkCommandBuffer cmd) const;

  // Adds the area tables and the bake to `push` (VERSOR_SURFACE_SAMPLING_BINDING_*).
  gpu::DescriptorPush& push_sampling(gpu::DescriptorPush& push) const;

  const BakedSurface& baked() const { return baked_; }
  const AreaDistribution& distribution() const { return distribution_; }
  const SurfaceDistribution& tables() const { return tables_; }
  const std::string& name() const { return name_; }  // "<what> on instance N of scene 'S'"
  uint32_t instance() const { return instance_; }
  bool follows_pose() const { return deforming_; }

 private:
  BakedSurface first_bake(const Scene& source, VkExtent2D extent) const;
  // The instance's morph and skinning dispatches, then its bake into `target`.
  void record_pose_into(VkCommandBuffer cmd, const BakedSurface& target) const;

  gpu::Context& context_;
  const GpuScene& scene_;
  uint32_t instance_;
  std::string name_;
  bool deforming_;  // skinned or morphed: baked again from each pose
  SurfaceBaker baker_;
  MorphPass morph_;
  SkinningPass skinning_;
  BakedSurface baked_;
  AreaDistribution distribution_;
  SurfaceDistribution tables_;
  gpu::Sampler texel_sampler_;
};

}  // namespace versor::render
