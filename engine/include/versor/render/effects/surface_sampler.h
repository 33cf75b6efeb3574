// Points drawn uniformly by area on a baked surface, on the GPU
// (shaders/surface_samples.comp.glsl): sample i of a seed is the texel that random_bits(seed, i, 0)
// picks through the bake's area distribution (engine/geometry/area_distribution.h), with that
// texel's baked position, handedness and quaternion. Reproducible for a seed; the CPU's pick_texel
// makes the same choices.
#pragma once

#include <vulkan/vulkan.h>

#include "versor/geometry/area_distribution.h"
#include "versor/gpu/buffer.h"
#include "versor/gpu/lazy_pipeline.h"
#include "versor/gpu/shader.h"
#include "versor/gpu/texture.h"
#include "versor/render/effects/surface_bake.h"

namespace versor::render {

// A bake's area distribution on the device.
struct SurfaceDistribution {
  gpu::Buffer texels, cumulative;
  uint32_t covered = 0;     // covered texels
  double total_area = 0.0;  // world units squared
};

// Uploads `distribution` (area_distribution of a bake's texel areas). Throws versor::Error
// naming `name` when no texel of the bake is covered: there is no surface to sample.
SurfaceDistribution upload_surface_distribution(gpu::Context& context,
                                                const AreaDistribution& distribution,
                                                const std::string& name);

// Adds the tables and the bake (VERSOR_SURFACE_SAMPLING_INPUT_BINDINGS) to `push`; the bake read
// through `sampler` (nearest texels).
gpu::DescriptorPush& push_surface_sampling(gpu::DescriptorPush& push, const BakedSurface& baked,
                                           const SurfaceDistribution& tables, VkSampler sampler);

class SurfaceSampler {
 public:
  // Throws versor::Error when the shader is missing or the pipeline cannot be made.
  explicit SurfaceSampler(gpu::Context& context);

  // Records the computation of `count` samples for `seed` into `samples` (GpuSurfaceSample each,
  // a storage buffer of at least count * 48 bytes), readable by compute and vertex stages after.
  void record(VkCommandBuffer cmd, const BakedSurface& baked, const SurfaceDistribution& tables,
              uint32_t seed, uint32_t count, const gpu::Buffer& samples) const;

 private:
  gpu::Context& context_;
  gpu::ShaderModule shader_;
  gpu::PipelineLayout layout_;
  gpu::LazyPipeline pipeline_;
  gpu::Sampler texel_sampler_;
};

}  // namespace versor::render
