#include "versor/render/resources/render_targets.h"

#include "versor/error.h"

namespace versor::render {

namespace {

gpu::ImageDesc depth_desc(VkExtent2D extent) {
  if (extent.width == 0 || extent.height == 0)
    throw Error("a frame of " + std::to_string(extent.width) + " x " +
                std::to_string(extent.height) + " pixels has nothing to draw into");
  return gpu::ImageDesc{extent,
                        ScenePasses::kDepthFormat,
                        GBuffer::kDepthUsage,
                        VK_IMAGE_ASPECT_DEPTH_BIT,
                        VK_SAMPLE_COUNT_1_BIT,
                        "frame depth"};
}

}  // namespace

RenderTargets::RenderTargets(gpu::Context& context, VkExtent2D extent)
    : extent_(extent),
      depth_(context, depth_desc(extent)),
      gbuffer_(context, extent),
      pyramid_(context, extent),
      context_(&context) {}

FrameTargets RenderTargets::frame(VkImage color_image, VkImageView color,
                                  VkImageLayout final_layout, bool transmission) {
  if (transmission && !transmission_)
    transmission_ = std::make_unique<TransmissionSource>(*context_, extent_);
  return FrameTargets{color_image,   color,     final_layout,
                      depth_.handle(), depth_.view(), extent_,
                      &gbuffer_,       &pyramid_,     transmission ? transmission_.get() : nullptr};
}

}  // namespace versor::render
