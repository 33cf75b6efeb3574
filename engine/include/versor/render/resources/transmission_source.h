// The opaque scene's picture as KHR_materials_transmission reads it (one per frame size): after
// the opaque passes, the background, points and lines, the colour target is copied into this
// image and mip-mapped, and the transmissive surfaces drawn next sample it along their refracted
// rays, the rougher at blurrier levels (shaders/transmission.glsl). It holds the picture's
// colours (sRGB, tone mapped); the shader undoes the tone mapping.
#pragma once

#include <vulkan/vulkan.h>

#include "versor/gpu/image.h"
#include "versor/gpu/texture.h"

namespace versor::render {

class TransmissionSource {
 public:
  static constexpr VkFormat kFormat = VK_FORMAT_R8G8B8A8_SRGB;
  // What a frame's colour target needs for the copy.
  static constexpr VkImageUsageFlags kColorUsage = VK_IMAGE_USAGE_TRANSFER_SRC_BIT;

  // Throws versor::Error when the device cannot make it.
  TransmissionSource(gpu::Context& context, VkExtent2D extent);

  // Records the copy of `color_image` (extent() large, in COLOR_ATTACHMENT_OPTIMAL after colour
  // writes; left so, with those writes and the copy's read ordered before later colour writes) and
  // its mip chain, ready for fragment-shader reads. Outside dynamic rendering.
  void record_copy(VkCommandBuffer cmd, VkImage color_image) const;

  VkImageView view() const { return image_.view(); }
  VkSampler sampler() const { return sampler_.handle(); }
  VkExtent2D extent() const { return extent_; }

 private:
  VkExtent2D extent_;
  uint32_t levels_;
  gpu::Image image_;
  gpu::Sampler sampler_;
};

}  // namespace versor::render
