// Copying an 8-bit RGBA colour image back to the CPU.
#pragma once

#include <vulkan/vulkan.h>

#include "versor/gpu/buffer.h"
#include "versor/gpu/image.h"
#include "versor/gpu/image_file.h"

namespace versor::gpu {

class Context;

// A host-visible buffer large enough for the image's pixels (4 bytes each).
Buffer create_readback_buffer(Context& context, const Image& image);

// Records the copy of `image` (in TRANSFER_SRC_OPTIMAL layout, colour aspect, 4 bytes per pixel)
// into `destination`. The caller makes the copy visible to the host before reading (the fence
// wait of submit_and_wait does, since readback memory is host-coherent).
void record_readback(VkCommandBuffer cmd, const Image& image, const Buffer& destination);

// The pixels of a finished readback.
RgbaImage rgba_image_from_readback(const Buffer& readback, VkExtent2D extent);

}  // namespace versor::gpu
