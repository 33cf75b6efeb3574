// What the forward path shows where no surface is: the environment along each pixel's ray or the
// flat background colour (GpuView.shading.w), drawn after the opaque scene over the pixels whose
// depth is still the far plane. (The deferred lighting pass writes the same in its compute pass.)
#pragma once

#include <vulkan/vulkan.h>

#include "versor/gpu/pipeline.h"
#include "versor/gpu/program.h"
#include "versor/render/resources/gpu_scene.h"

namespace versor::render {

class BackgroundPass {
 public:
  BackgroundPass(gpu::Context& context, VkFormat color_format, VkFormat depth_format);

  // Inside dynamic rendering on the colour target and the scene's depth target.
  void record(VkCommandBuffer cmd, const GpuScene& scene, VkExtent2D extent) const;

 private:
  gpu::Program program_;
  gpu::Pipeline pipeline_;
};

}  // namespace versor::render
