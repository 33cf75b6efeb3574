#include "versor/gpu/texture.h"

#include <algorithm>
#include <bit>
#include <cstring>
#include <utility>

#include "versor/error.h"
#include "versor/gpu/buffer.h"
#include "versor/gpu/commands.h"
#include "versor/gpu/context.h"
#include "versor/gpu/vk_check.h"

namespace versor::gpu {

SamplerDesc texel_sampler_desc() {
  SamplerDesc d;
  d.mag = d.min = VK_FILTER_NEAREST;
  d.mip = VK_SAMPLER_MIPMAP_MODE_NEAREST;
  d.mipmaps = false;
  d.wrap_u = d.wrap_v = VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_EDGE;
  return d;
}

// Textures are read by fragment shaders and by compute passes (the environment's prefiltering).
constexpr VkPipelineStageFlags2 kShaderStages =
    VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT | VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT;

void record_mip_chain(VkCommandBuffer cmd, VkImage image, VkExtent2D extent, uint32_t levels,
                      VkPipelineStageFlags2 readers) {
  // Each level from the one above: that level becomes a transfer source, the next is written.
  int32_t w = int32_t(extent.width), h = int32_t(extent.height);
  for (uint32_t level = 1; level < levels; ++level) {
    transition_image(cmd, {image, VK_IMAGE_ASPECT_COLOR_BIT, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL,
                           VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, VK_PIPELINE_STAGE_2_ALL_TRANSFER_BIT,
                           VK_ACCESS_2_TRANSFER_WRITE_BIT, VK_PIPELINE_STAGE_2_ALL_TRANSFER_BIT,
                           VK_ACCESS_2_TRANSFER_READ_BIT, level - 1, 1});
    const int32_t nw = std::max(1, w / 2), nh = std::max(1, h / 2);
    VkImageBlit region{};
    region.srcSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, level - 1, 0, 1};
    region.srcOffsets[1] = {w, h, 1};
    region.dstSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, level, 0, 1};
    region.dstOffsets[1] = {nw, nh, 1};
    vkCmdBlitImage(cmd, image, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, image,
                   VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, 1, &region, VK_FILTER_LINEAR);
    w = nw, h = nh;
  }
  // All levels to shader reads: those above the last were blit sources, the last was written.
  if (levels > 1) {
    transition_image(cmd, {image, VK_IMAGE_ASPECT_COLOR_BIT, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL,
                           VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL, VK_PIPELINE_STAGE_2_ALL_TRANSFER_BIT,
                           VK_ACCESS_2_TRANSFER_READ_BIT, readers, VK_ACCESS_2_SHADER_SAMPLED_READ_BIT, 0,
                           levels - 1});
  }
  transition_image(cmd, {image, VK_IMAGE_ASPECT_COLOR_BIT, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL,
                         VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL, VK_PIPELINE_STAGE_2_ALL_TRANSFER_BIT,
                         VK_ACCESS_2_TRANSFER_WRITE_BIT, readers, VK_ACCESS_2_SHADER_SAMPLED_READ_BIT,
                         levels - 1, 1});
}

Image upload_texture(Context& context, const TextureUpload& upload) {
  if (upload.width == 0 || upload.height == 0 || !upload.rgba)
    throw Error("texture " + upload.name + " has no pixels");
  const VkFormat format = upload.format != VK_FORMAT_UNDEFINED ? upload.format
                          : upload.srgb                        ? VK_FORMAT_R8G8B8A8_SRGB
                                                               : VK_FORMAT_R8G8B8A8_UNORM;
  VkFormatProperties properties;
  vkGetPhysicalDeviceFormatProperties(context.physical_device(), format, &properties);
  const VkFormatFeatureFlags blit = VK_FORMAT_FEATURE_BLIT_SRC_BIT |
                                    VK_FORMAT_FEATURE_BLIT_DST_BIT |
                                    VK_FORMAT_FEATURE_SAMPLED_IMAGE_FILTER_LINEAR_BIT;
  const bool can_blit = (properties.optimalTilingFeatures & blit) == blit;
  const uint32_t levels = upload.mipmaps && can_blit
                              ? uint32_t(std::bit_width(std::max(upload.width, upload.height)))
                              : 1u;

  ImageDesc desc;
  desc.extent = {upload.width, upload.height};
  desc.format = format;
  desc.usage = VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_TRANSFER_DST_BIT |
               VK_IMAGE_USAGE_TRANSFER_SRC_BIT;
  desc.name = upload.name;
  desc.mip_levels = levels;
  Image image(context, desc);

  const VkDeviceSize bytes = VkDeviceSize(upload.width) * upload.height * upload.texel_bytes;
  Buffer staging(context, bytes, VK_BUFFER_USAGE_TRANSFER_SRC_BIT, MemoryUsage::upload,
                 upload.name + " staging");
  std::memcpy(staging.mapped(), upload.rgba, bytes);

  submit_and_wait(context, "uploading texture " + upload.name, [&](VkCommandBuffer cmd) {
    transition_image(
        cmd, {image.handle(), VK_IMAGE_ASPECT_COLOR_BIT, VK_IMAGE_LAYOUT_UNDEFINED,
              VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, VK_PIPELINE_STAGE_2_NONE, VK_ACCESS_2_NONE,
              VK_PIPELINE_STAGE_2_ALL_TRANSFER_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT});
    VkBufferImageCopy region{};
    region.imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
    region.imageExtent = {upload.width, upload.height, 1};
    vkCmdCopyBufferToImage(cmd, staging.handle(), image.handle(),
                           VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, 1, &region);

    record_mip_chain(cmd, image.handle(), {upload.width, upload.height}, levels, kShaderStages);
  });
  return image;
}

Sampler::Sampler(Context& context, const SamplerDesc& desc) {
  VkSamplerCreateInfo info{VK_STRUCTURE_TYPE_SAMPLER_CREATE_INFO};
  info.magFilter = desc.mag;
  info.minFilter = desc.min;
  info.mipmapMode = desc.mip;
  info.addressModeU = desc.wrap_u;
  info.addressModeV = desc.wrap_v;
  info.addressModeW = VK_SAMPLER_ADDRESS_MODE_REPEAT;
  info.maxLod = desc.mipmaps ? VK_LOD_CLAMP_NONE : 0.0f;
  info.compareEnable = desc.compare != VK_COMPARE_OP_NEVER;
  info.compareOp = desc.compare;
  VkSampler sampler = VK_NULL_HANDLE;
  VK_CHECK(vkCreateSampler(context.device(), &info, nullptr, &sampler),
           "creating a texture sampler");
  sampler_ = {context.device(), sampler};
}

}  // namespace versor::gpu
