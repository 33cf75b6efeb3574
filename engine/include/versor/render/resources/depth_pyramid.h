// The depth pyramid of one target size (shared/depth_pyramid.h): an R32_SFLOAT image whose level 0
// is the frame's depth and each further level half as large, holding the farthest depth below it,
// for the camera's occlusion culling (CullingPass). Built each frame by DepthPyramidPass from the
// early phase's depth; kept in GENERAL layout. Like the depth target, one per size, shared by the
// frames in flight (each frame's passes wait for the previous frame's use).
#pragma once

#include <vulkan/vulkan.h>

#include "versor/gpu/image.h"
#include "versor/gpu/texture.h"

namespace versor::render {

class DepthPyramid {
 public:
  static constexpr VkFormat kFormat = VK_FORMAT_R32_SFLOAT;

  // Throws versor::Error when the device cannot make an R32_SFLOAT storage image of that size.
  DepthPyramid(gpu::Context& context, VkExtent2D extent);

  VkExtent2D extent() const { return extent_; }
  uint32_t levels() const { return levels_; }
  VkExtent2D level_extent(uint32_t level) const;
  const gpu::Image& image() const { return image_; }
  // Nearest, clamped: the culling and build shaders read texels with texelFetch.
  VkSampler sampler() const { return sampler_.handle(); }

 private:
  VkExtent2D extent_;
  uint32_t levels_;
  gpu::Image image_;
  gpu::Sampler sampler_;
};

}  // namespace versor::render
