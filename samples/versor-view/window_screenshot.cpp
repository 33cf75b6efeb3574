#include "window_screenshot.h"

#include <cstring>

#include "versor/error.h"
#include "versor/gpu/commands.h"
#include "versor/gpu/image.h"
#include "versor/gpu/image_file.h"

WindowScreenshot::WindowScreenshot(versor::gpu::Context& context, VkCommandBuffer cmd,
                                   VkImage image, VkFormat format, VkExtent2D extent,
                                   std::filesystem::path file)
    : extent_(extent), file_(std::move(file)) {
  switch (format) {
    case VK_FORMAT_B8G8R8A8_SRGB:
    case VK_FORMAT_B8G8R8A8_UNORM:
      bgra_ = true;
      break;
    case VK_FORMAT_R8G8B8A8_SRGB:
    case VK_FORMAT_R8G8B8A8_UNORM:
      bgra_ = false;
      break;
    default:
      throw versor::Error("a screenshot of a " + versor::gpu::format_name(format) +
                          " window is not supported (8-bit RGBA or BGRA only)");
  }
  pixels_ = versor::gpu::Buffer(context, VkDeviceSize(extent.width) * extent.height * 4,
                                VK_BUFFER_USAGE_TRANSFER_DST_BIT,
                                versor::gpu::MemoryUsage::readback, "window screenshot");
  VkBufferImageCopy region{};
  region.imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
  region.imageExtent = {extent.width, extent.height, 1};
  vkCmdCopyImageToBuffer(cmd, image, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, pixels_.handle(), 1,
                         &region);
  versor::gpu::memory_barrier(cmd, VK_PIPELINE_STAGE_2_COPY_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT,
                              VK_PIPELINE_STAGE_2_HOST_BIT, VK_ACCESS_2_HOST_READ_BIT);
  versor::gpu::transition_image(
      cmd, {image, VK_IMAGE_ASPECT_COLOR_BIT, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL,
            VK_IMAGE_LAYOUT_PRESENT_SRC_KHR, VK_PIPELINE_STAGE_2_COPY_BIT, VK_ACCESS_2_NONE,
            VK_PIPELINE_STAGE_2_NONE, VK_ACCESS_2_NONE});
}

void WindowScreenshot::write() const {
  versor::gpu::RgbaImage image{extent_.width, extent_.height, {}};
  image.pixels.resize(size_t(extent_.width) * extent_.height * 4);
  std::memcpy(image.pixels.data(), pixels_.mapped(), image.pixels.size());
  for (size_t i = 0; i < image.pixels.size(); i += 4) {
    if (bgra_) std::swap(image.pixels[i], image.pixels[i + 2]);
    image.pixels[i + 3] = 255;  // the window is opaque
  }
  versor::gpu::write_png(file_, image);
}
