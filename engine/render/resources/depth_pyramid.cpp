#include "versor/render/resources/depth_pyramid.h"

#include <algorithm>

#include "shared/depth_pyramid.h"
#include "versor/gpu/commands.h"

namespace versor::render {

namespace {

// The image is made a power of two on each side, so that its mip chain (sizes halved, rounded
// down) holds the pyramid's levels (halved, rounded up); texels past a level's size are unused.
VkExtent2D image_extent(VkExtent2D extent) {
  const auto up = [](uint32_t n) {
    uint32_t p = 1;
    while (p < n) p *= 2;
    return p;
  };
  return {up(extent.width), up(extent.height)};
}

uint32_t level_count(VkExtent2D extent) {
  uint32_t levels = 1;
  for (uint32_t w = extent.width, h = extent.height;
       (w > 1 || h > 1) && levels < VERSOR_PYRAMID_MAX_LEVELS; ++levels) {
    w = shader::pyramid_level_size(w);
    h = shader::pyramid_level_size(h);
  }
  return levels;
}

}  // namespace

DepthPyramid::DepthPyramid(gpu::Context& context, VkExtent2D extent)
    : extent_(extent),
      levels_(level_count(extent)),
      image_(context, gpu::ImageDesc{image_extent(extent), kFormat,
                                     VK_IMAGE_USAGE_STORAGE_BIT | VK_IMAGE_USAGE_SAMPLED_BIT |
                                         VK_IMAGE_USAGE_TRANSFER_SRC_BIT,
                                     VK_IMAGE_ASPECT_COLOR_BIT, VK_SAMPLE_COUNT_1_BIT,
                                     "depth pyramid", levels_, true}),
      sampler_(context, gpu::texel_sampler_desc()) {
  // Bound (unread) by the culling pass before its first build: in its layout from the start.
  gpu::submit_and_wait(context, "preparing the depth pyramid", [&](VkCommandBuffer cmd) {
    gpu::transition_image(cmd,
                          {image_.handle(), VK_IMAGE_ASPECT_COLOR_BIT, VK_IMAGE_LAYOUT_UNDEFINED,
                           VK_IMAGE_LAYOUT_GENERAL, VK_PIPELINE_STAGE_2_NONE, VK_ACCESS_2_NONE,
                           VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT, VK_ACCESS_2_NONE});
  });
}

VkExtent2D DepthPyramid::level_extent(uint32_t level) const {
  VkExtent2D e = extent_;
  for (uint32_t l = 0; l < level; ++l)
    e = {shader::pyramid_level_size(e.width), shader::pyramid_level_size(e.height)};
  return e;
}

}  // namespace versor::render
