// Compute skinning (in place of the chapter's transform feedback): one dispatch per skinned
// instance of a GpuScene, dual quaternions for the quaternion pipeline
// (shaders/skinning_dq.comp.glsl) or linear blend with matrices for the reference pipeline
// (skinning_lbs.comp.glsl), writing the GpuSkinnedInstance buffers the draws read. ScenePasses
// records it at the start of each frame.
#pragma once

#include <vulkan/vulkan.h>

#include "versor/gpu/lazy_pipeline.h"
#include "versor/render/frame/render_paths.h"
#include "versor/render/resources/gpu_scene.h"

namespace versor::render {

class SkinningPass {
 public:
  // Throws versor::Error when a shader is missing or a pipeline cannot be created.
  explicit SkinningPass(gpu::Context& context);

  // Records the dispatches of `tangents`'s variant (nothing when the scene has no skinned
  // instance), with the barriers that order them after the previous frame's vertex reads and before
  // this frame's vertex and compute reads. Precondition: scene.update_frame wrote this frame's
  // bones.
  void record(VkCommandBuffer cmd, const GpuScene& scene, TangentPath tangents) const;

 private:
  gpu::Program program_;  // both variants' shaders
  gpu::LazyPipeline dq_, lbs_;
};

}  // namespace versor::render
