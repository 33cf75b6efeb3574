// An image of the application's that Versor records its frame into (Renderer::record), with a
// buffer to read it back: what the tests of recording into an application's own target draw into.
#pragma once

#include <vulkan/vulkan.h>

#include "versor/gpu/buffer.h"
#include "versor/gpu/commands.h"
#include "versor/gpu/image.h"
#include "versor/gpu/readback.h"
#include "versor/renderer.h"

namespace versor::test {

// An sRGB colour image of the application's own format and usage (colour attachment, transfer
// source and destination), left in TRANSFER_SRC_OPTIMAL by the frame.
struct AppImage {
  gpu::Image image;
  gpu::Buffer readback;
  AppImage(gpu::Context& context, VkExtent2D size)
      : image(
            context,
            gpu::ImageDesc{size, VK_FORMAT_R8G8B8A8_SRGB,
                           VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | VK_IMAGE_USAGE_TRANSFER_DST_BIT |
                               VK_IMAGE_USAGE_TRANSFER_SRC_BIT,
                           VK_IMAGE_ASPECT_COLOR_BIT, VK_SAMPLE_COUNT_1_BIT, "application image"}),
        readback(gpu::create_readback_buffer(context, image)) {}
  // The image as Renderer::record takes it.
  TargetImage target() const {
    return TargetImage{image.handle(), image.view(), VK_FORMAT_R8G8B8A8_SRGB, image.desc().extent,
                       VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL};
  }
  // Records the copy of the image into the read-back buffer, made visible to the host; after the
  // frame, in the same command buffer.
  void record_readback(VkCommandBuffer cmd) const {
    gpu::record_readback(cmd, image, readback);
    gpu::memory_barrier(cmd, VK_PIPELINE_STAGE_2_COPY_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT,
                        VK_PIPELINE_STAGE_2_HOST_BIT, VK_ACCESS_2_HOST_READ_BIT);
  }
  // The pixels read back, once the commands have run.
  gpu::RgbaImage pixels() const {
    return gpu::rgba_image_from_readback(readback, image.desc().extent);
  }
};

}  // namespace versor::test
