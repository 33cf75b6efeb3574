// glTF alphaMode BLEND and KHR_materials_transmission: the blended and transmissive draws (the
// transmissive ones reading the opaque scene's copy), after the opaque scene (and, on the deferred path,
// after its lighting), drawn back to front (GpuScene::blended_order) with the depth test against
// the opaque depth and without depth writes, each blended over what is behind it. A double-sided
// blended surface is drawn twice, its back faces first, so that its near side covers its far
// side. Lit per fragment over the whole light list (the many-lights forward shaders).
#pragma once

#include <vulkan/vulkan.h>

#include "versor/gpu/program.h"
#include "versor/render/frame/render_paths.h"
#include "versor/render/passes/shadowed_pipeline.h"
#include "versor/render/resources/gpu_scene.h"
#include "versor/render/resources/transmission_source.h"

namespace versor::render {

class BlendPass {
 public:
  BlendPass(gpu::Context& context, VkFormat color_format, VkFormat depth_format);

  // Inside dynamic rendering on the colour target and the opaque scene's depth target.
  // `transmission`: the opaque scene's copy transmissive surfaces read (null: the scene has none).
  void record(VkCommandBuffer cmd, const GpuScene& scene, VkExtent2D extent, TangentPath tangents,
              const TransmissionSource* transmission = nullptr) const;

 private:
  gpu::Program quat_, tbn_;                  // the many-lights forward shaders of each vertex path
  ShadowedPipeline quat_front_, quat_back_;  // front faces (back culled), back faces (front culled)
  ShadowedPipeline tbn_front_, tbn_back_;
};

}  // namespace versor::render
