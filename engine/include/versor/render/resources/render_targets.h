// The targets a frame draws into besides its colour image, for one size: depth, the deferred
// pipeline's G-buffer, the depth pyramid occlusion culling reads and the copy of the opaque scene
// transmissive materials read. Made in one place for every
// front end (Renderer::record, render_image, OffscreenRenderer).
#pragma once

#include <vulkan/vulkan.h>

#include "versor/gpu/image.h"
#include "versor/render/frame/scene_passes.h"
#include "versor/render/resources/depth_pyramid.h"
#include "versor/render/resources/gbuffer.h"
#include "versor/render/resources/transmission_source.h"

#include <memory>

namespace versor::render {

class RenderTargets {
 public:
  // Throws versor::Error when the device cannot make targets of `extent` (0 x 0 included).
  RenderTargets(gpu::Context& context, VkExtent2D extent);

  VkExtent2D extent() const { return extent_; }
  // What ScenePasses::record draws into: these targets with the colour image given, which ends
  // in `final_layout`. With `transmission` (the scene has transmissive materials and the colour
  // image has TransmissionSource::kColorUsage) the copy they read too, made on first use.
  // Precondition: the colour image is extent() large.
  FrameTargets frame(VkImage color_image, VkImageView color, VkImageLayout final_layout,
                     bool transmission = false);

 private:
  VkExtent2D extent_;
  gpu::Image depth_;
  GBuffer gbuffer_;
  DepthPyramid pyramid_;
  gpu::Context* context_;
  std::unique_ptr<TransmissionSource> transmission_;  // made for the first transmissive scene
};

}  // namespace versor::render
