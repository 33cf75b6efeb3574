// Copying a colour image back to the CPU: 8-bit RGBA images as RgbaImage, 32-bit float RGBA ones
// as floats.
#pragma once

#include <vulkan/vulkan.h>

#include <vector>

#include <glm/glm.hpp>

#include "versor/gpu/buffer.h"
#include "versor/gpu/image.h"
#include "versor/gpu/image_file.h"

namespace versor::gpu {

class Context;

// A host-visible buffer large enough for the image's pixels (bytes_per_pixel each).
Buffer create_readback_buffer(Context& context, const Image& image, uint32_t bytes_per_pixel = 4);

// Records the copy of `image` (in TRANSFER_SRC_OPTIMAL layout, colour aspect, tightly packed)
// into `destination`. The caller makes the copy visible to the host before reading (the fence
// wait of submit_and_wait does, since readback memory is host-coherent).
void record_readback(VkCommandBuffer cmd, const Image& image, const Buffer& destination);

// The pixels of a finished readback.
RgbaImage rgba_image_from_readback(const Buffer& readback, VkExtent2D extent);
// The pixels of a finished readback of an R32G32B32A32_SFLOAT image, row by row.
std::vector<glm::vec4> vec4_pixels_from_readback(const Buffer& readback, VkExtent2D extent);

}  // namespace versor::gpu
