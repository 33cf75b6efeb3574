// Morph targets in a compute pass (shaders/morph.comp.glsl): one dispatch per morphed instance of
// a GpuScene, writing its GpuMorphedInstance buffers (the morphed positions, the frame quaternions
// derived again by Algorithm 2.1, and the reference pipeline's normals and tangents). ScenePasses
// records it at the start of each frame, before skinning.
#pragma once

#include <vulkan/vulkan.h>

#include "versor/gpu/lazy_pipeline.h"
#include "versor/render/resources/gpu_scene.h"

namespace versor::render {

class MorphPass {
 public:
  // Throws versor::Error when the shader is missing or the pipeline cannot be created.
  explicit MorphPass(gpu::Context& context);

  // Records the dispatches (nothing when the scene has no morphed instance), with the barriers
  // that order them after the previous frame's reads and before this frame's vertex and compute
  // (skinning) reads. Precondition: scene.update_frame wrote this frame's weights.
  void record(VkCommandBuffer cmd, const GpuScene& scene) const;

 private:
  gpu::Program program_;
  gpu::LazyPipeline pipeline_;
};

}  // namespace versor::render
