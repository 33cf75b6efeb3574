#include "versor/gpu/readback.h"
#include "versor/error.h"

#include <cassert>
#include <cstring>

#include "versor/gpu/context.h"

namespace versor::gpu {

Buffer create_readback_buffer(Context& context, const Image& image, uint32_t bytes_per_pixel) {
  const VkExtent2D e = image.desc().extent;
  return Buffer(context, VkDeviceSize(e.width) * e.height * bytes_per_pixel,
                VK_BUFFER_USAGE_TRANSFER_DST_BIT, MemoryUsage::readback,
                image.desc().name + " readback");
}

void record_readback(VkCommandBuffer cmd, const Image& image, const Buffer& destination) {
  const VkExtent2D e = image.desc().extent;
  VkBufferImageCopy region{};
  region.imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
  region.imageExtent = {e.width, e.height, 1};
  vkCmdCopyImageToBuffer(cmd, image.handle(), VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL,
                         destination.handle(), 1, &region);
}

RgbaImage rgba_image_from_readback(const Buffer& readback, VkExtent2D extent) {
  assert(readback.mapped());
  RgbaImage image;
  image.width = extent.width;
  image.height = extent.height;
  image.pixels.resize(size_t(extent.width) * extent.height * 4);
  if (readback.size() < image.pixels.size())
    throw Error("readback buffer " + readback.name() + " is smaller than a " +
                std::to_string(extent.width) + "x" + std::to_string(extent.height) + " image");
  std::memcpy(image.pixels.data(), readback.mapped(), image.pixels.size());
  return image;
}

std::vector<glm::vec4> vec4_pixels_from_readback(const Buffer& readback, VkExtent2D extent) {
  assert(readback.mapped());
  std::vector<glm::vec4> pixels(size_t(extent.width) * extent.height);
  if (readback.size() < pixels.size() * sizeof(glm::vec4))
    throw Error("readback buffer " + readback.name() + " is smaller than a " +
                std::to_string(extent.width) + "x" + std::to_string(extent.height) + " image");
  std::memcpy(pixels.data(), readback.mapped(), pixels.size() * sizeof(glm::vec4));
  return pixels;
}

}  // namespace versor::gpu
