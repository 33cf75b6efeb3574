// Sampled 2D textures: upload of 8-bit RGBA pixels with a full mip chain made on the GPU, and
// samplers.
#pragma once

#include <vulkan/vulkan.h>

#include <cstdint>
#include <string>

#include "versor/gpu/image.h"
#include "versor/gpu/unique_handle.h"

namespace versor::gpu {

class Context;

struct TextureUpload {
  uint32_t width = 0, height = 0;
  const uint8_t* rgba = nullptr;  // width * height texels, top row first
  bool srgb = true;  // colour data (sampled with sRGB decoding) or linear (normal maps)
  bool mipmaps = true;
  std::string name;
  // Another texel format (e.g. R16G16B16A16_SFLOAT for light), `texel_bytes` each; UNDEFINED:
  // 8-bit RGBA, sRGB or linear as above.
  VkFormat format = VK_FORMAT_UNDEFINED;
  uint32_t texel_bytes = 4;
};

// Creates, fills and mip-maps the texture; it is left in SHADER_READ_ONLY_OPTIMAL. Mips are made
// by linear blits when the format supports them, otherwise the texture gets one level. Throws
// versor::Error naming the texture when the device cannot create it.
Image upload_texture(Context& context, const TextureUpload& upload);

// Records the mip levels 1 to levels - 1 of `image` (extent its level 0's) from level 0 by linear
// blits, and leaves every level in SHADER_READ_ONLY_OPTIMAL for `readers`. Precondition: every
// level is in TRANSFER_DST_OPTIMAL, level 0 written, and the format can be blitted with linear
// filtering; the image has TRANSFER_SRC and TRANSFER_DST usage.
void record_mip_chain(VkCommandBuffer cmd, VkImage image, VkExtent2D extent, uint32_t levels,
                      VkPipelineStageFlags2 readers);

struct SamplerDesc {
  VkFilter mag = VK_FILTER_LINEAR;
  VkFilter min = VK_FILTER_LINEAR;
  VkSamplerMipmapMode mip = VK_SAMPLER_MIPMAP_MODE_LINEAR;
  bool mipmaps = true;
  VkSamplerAddressMode wrap_u = VK_SAMPLER_ADDRESS_MODE_REPEAT;
  VkSamplerAddressMode wrap_v = VK_SAMPLER_ADDRESS_MODE_REPEAT;
  // A depth-comparison sampler (sampler2DShadow) with this operator; NEVER: none.
  VkCompareOp compare = VK_COMPARE_OP_NEVER;
};

// Nearest filtering, no mipmaps, clamped: for reading render targets texel by texel (texelFetch).
SamplerDesc texel_sampler_desc();

// Move-only.
class Sampler {
 public:
  Sampler(Context& context, const SamplerDesc& desc);

  VkSampler handle() const { return sampler_.get(); }

 private:
  UniqueHandle<VkSampler, vkDestroySampler> sampler_;
};

}  // namespace versor::gpu
