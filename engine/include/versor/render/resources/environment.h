// An environment on the device, prefiltered once when it is made: the radiance image (mip-mapped),
// its diffuse irradiance as 9 spherical-harmonic coefficients, the GGX-prefiltered specular chain
// and the split-sum BRDF table (shared/environment.h). Every PBR pass reads these three.
#pragma once

#include <vulkan/vulkan.h>

#include <memory>
#include <string>

#include "versor/gpu/buffer.h"
#include "versor/gpu/image.h"
#include "versor/gpu/texture.h"
#include "versor/scene/environment_image.h"

namespace versor::gpu {
class Context;
}

namespace versor::render {

class Environment {
 public:
  // Uploads and prefilters `image` on the GPU (waits for it). Throws versor::Error naming the
  // image when the device cannot hold it (every side at most the device's image limit).
  Environment(gpu::Context& context, const EnvironmentImage& image);

  // The built-in procedural sky (procedural_sky()), made once per Context and shared
  // (gpu::Context::shared_object).
  static std::shared_ptr<const Environment> sky(gpu::Context& context);

  const std::string& name() const { return name_; }
  const gpu::Buffer& irradiance() const { return irradiance_; }  // GpuIrradiance, host-visible
  const gpu::Image& specular() const { return specular_; }
  const gpu::Image& brdf_table() const { return brdf_table_; }
  VkSampler specular_sampler() const { return specular_sampler_.handle(); }
  VkSampler table_sampler() const { return table_sampler_.handle(); }
  // Wall-clock time of the upload and the prefiltering, for the docs and the benchmarks.
  double upload_ms() const { return upload_ms_; }
  double prefilter_ms() const { return prefilter_ms_; }

 private:
  std::string name_;
  gpu::Image radiance_;
  gpu::Buffer irradiance_;
  gpu::Image specular_;
  gpu::Image brdf_table_;
  gpu::Sampler specular_sampler_;
  gpu::Sampler table_sampler_;
  double upload_ms_ = 0.0;
  double prefilter_ms_ = 0.0;
};

}  // namespace versor::render
