#include "versor/render/resources/transmission_source.h"

#include <algorithm>
#include <bit>

#include "versor/gpu/commands.h"

namespace versor::render {

namespace {

constexpr VkPipelineStageFlags2 kColorOutput = VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT;

gpu::SamplerDesc clamped_trilinear() {
  gpu::SamplerDesc d;
  d.wrap_u = d.wrap_v = VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_EDGE;
  return d;
}

}  // namespace

TransmissionSource::TransmissionSource(gpu::Context& context, VkExtent2D extent)
    : extent_(extent),
      levels_(uint32_t(std::bit_width(std::max(extent.width, extent.height)))),
      image_(context, gpu::ImageDesc{extent, kFormat,
                                     VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT |
                                         VK_IMAGE_USAGE_TRANSFER_DST_BIT,
                                     VK_IMAGE_ASPECT_COLOR_BIT, VK_SAMPLE_COUNT_1_BIT,
                                     "transmission source", levels_}),
      sampler_(context, clamped_trilinear()) {}

void TransmissionSource::record_copy(VkCommandBuffer cmd, VkImage color_image) const {
  gpu::transition_image(cmd, {color_image, VK_IMAGE_ASPECT_COLOR_BIT,
                              VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL,
                              VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, kColorOutput,
                              VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT, VK_PIPELINE_STAGE_2_BLIT_BIT,
                              VK_ACCESS_2_TRANSFER_READ_BIT});
  // The previous frame's transmissive draws read every level.
  gpu::transition_image(cmd, {image_.handle(), VK_IMAGE_ASPECT_COLOR_BIT, VK_IMAGE_LAYOUT_UNDEFINED,
                              VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL,
                              VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT, VK_ACCESS_2_NONE,
                              VK_PIPELINE_STAGE_2_ALL_TRANSFER_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT});
  VkImageBlit region{};
  region.srcSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
  region.dstSubresource = region.srcSubresource;
  region.srcOffsets[1] = {int32_t(extent_.width), int32_t(extent_.height), 1};
  region.dstOffsets[1] = region.srcOffsets[1];
  vkCmdBlitImage(cmd, color_image, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, image_.handle(),
                 VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, 1, &region, VK_FILTER_NEAREST);
  gpu::record_mip_chain(cmd, image_.handle(), extent_, levels_, VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT);
  gpu::transition_image(cmd, {color_image, VK_IMAGE_ASPECT_COLOR_BIT,
                              VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL,
                              VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL, VK_PIPELINE_STAGE_2_BLIT_BIT,
                              VK_ACCESS_2_NONE, kColorOutput,
                              VK_ACCESS_2_COLOR_ATTACHMENT_READ_BIT |
                                  VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT});
}

}  // namespace versor::render
