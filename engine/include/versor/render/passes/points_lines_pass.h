// glTF POINTS and LINES primitives (Scene::points_and_lines): drawn unlit in their material's base
// colour times COLOR_0, depth-tested and depth-writing like opaque surfaces, after the opaque
// scene of either lighting path (the deferred path draws them onto the lit picture, as it does
// blended surfaces).
#pragma once

#include <vulkan/vulkan.h>

#include "versor/gpu/lazy_pipeline.h"
#include "versor/render/resources/gpu_scene.h"

namespace versor::render {

class PointsLinesPass {
 public:
  // Throws versor::Error when a shader is missing, a pipeline cannot be created, or the device
  // cannot draw points larger than one pixel (VkPhysicalDeviceFeatures::largePoints).
  PointsLinesPass(gpu::Context& context, VkFormat color_format, VkFormat depth_format);

  // Inside dynamic rendering on the colour target and the scene's depth target.
  void record(VkCommandBuffer cmd, const GpuScene& scene, VkExtent2D extent) const;

 private:
  gpu::Program program_;
  gpu::LazyPipeline points_, lines_;
};

}  // namespace versor::render
