// A lit pass's pipeline in two builds: with shadow lookups, and with them compiled out
// (specialization constant VERSOR_SHADOW_LOOKUPS_CONSTANT, shaders/shadows.glsl), which the pass
// binds for frames that have no shadow views. Lavapipe's memory grows frame after frame while the
// lookups' code is in a pipeline in use, so frames without shadows do without it. Each build is
// made when a frame first needs it.
#pragma once

#include "versor/gpu/lazy_pipeline.h"
#include "versor/render/resources/gpu_scene.h"

namespace versor::render {

class ShadowedPipeline {
 public:
  // With `program`'s layout (and for compute, its shader `compute`); the program must outlive
  // this object.
  ShadowedPipeline(const gpu::Program& program, const gpu::GraphicsPipelineDesc& desc);
  ShadowedPipeline(const gpu::Program& program, std::string_view compute, const std::string& name);

  // The build for `scene`'s current frame.
  VkPipeline handle(const GpuScene& scene) const;

 private:
  gpu::LazyPipeline with_, without_;
};

}  // namespace versor::render
