// The targets a frame draws into besides its colour image, for one size: depth, the deferred
// pipeline's G-buffer and the depth pyramid occlusion culling reads. Made in one place for every
// front end (Renderer::record, render_image, OffscreenRenderer).
#pragma once

#include <vulkan/vulkan.h>

#include "versor/gpu/image.h"
#include "versor/render/frame/scene_passes.h"
#include "versor/render/resources/depth_pyramid.h"
#include "versor/render/resources/gbuffer.h"

namespace versor::render {

class RenderTargets {
 public:
  // Throws versor::Error when the device cannot make targets of `extent` (0 x 0 included).
  RenderTargets(gpu::Context& context, VkExtent2D extent);

  VkExtent2D extent() const { return extent_; }
  // What ScenePasses::record draws into: these targets with the colour image given, which ends
  // in `final_layout`. Precondition: the colour image is extent() large.
  FrameTargets frame(VkImage color_image, VkImageView color, VkImageLayout final_layout) const;

 private:
  VkExtent2D extent_;
  gpu::Image depth_;
  GBuffer gbuffer_;
  DepthPyramid pyramid_;
};

}  // namespace versor::render
