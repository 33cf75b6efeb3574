#include <stb_image.h>

#include "versor/error.h"
#include "versor/scene/material.h"

namespace versor {

void decode(ImageData& image) {
  if (image.encoded.empty())
    throw Error("image '" + image.name + "' has no encoded data to decode");
  int width = 0, height = 0, channels = 0;
  stbi_uc* pixels = stbi_load_from_memory(image.encoded.data(), int(image.encoded.size()), &width,
                                          &height, &channels, 4);
  if (!pixels) {
    throw Error("image '" + image.name + "' cannot be decoded: " +
                (stbi_failure_reason() ? stbi_failure_reason() : "unknown format"));
  }
  image.width = uint32_t(width);
  image.height = uint32_t(height);
  image.rgba.assign(pixels, pixels + size_t(width) * size_t(height) * 4);
  stbi_image_free(pixels);
}

}  // namespace versor
