#include <stb_image.h>
#include <webp/decode.h>

#include <cstring>

#include "image_decoding.h"
#include "versor/error.h"
#include "versor/scene/material.h"

namespace versor {

bool is_ktx2(const uint8_t* bytes, size_t size) {
  static const uint8_t kMagic[12] = {0xAB, 'K', 'T', 'X', ' ', '2', '0', 0xBB, '\r', '\n', 0x1A, '\n'};
  return size >= sizeof(kMagic) && std::memcmp(bytes, kMagic, sizeof(kMagic)) == 0;
}

namespace {

bool is_webp(const uint8_t* bytes, size_t size) {
  return size >= 12 && std::memcmp(bytes, "RIFF", 4) == 0 && std::memcmp(bytes + 8, "WEBP", 4) == 0;
}

}  // namespace

bool decode_rgba(const uint8_t* bytes, size_t size, uint32_t& width, uint32_t& height,
                 std::vector<uint8_t>& rgba, std::string& error) {
  if (is_ktx2(bytes, size)) {
    error = "a KTX2 (KHR_texture_basisu) image, which Versor cannot transcode";
    return false;
  }
  if (is_webp(bytes, size)) {
    int w = 0, h = 0;
    uint8_t* pixels = WebPDecodeRGBA(bytes, size, &w, &h);
    if (!pixels) {
      error = "a WebP image that libwebp cannot decode";
      return false;
    }
    width = uint32_t(w);
    height = uint32_t(h);
    rgba.assign(pixels, pixels + size_t(w) * size_t(h) * 4);
    WebPFree(pixels);
    return true;
  }
  int w = 0, h = 0, channels = 0;
  stbi_uc* pixels = stbi_load_from_memory(bytes, int(size), &w, &h, &channels, 4);
  if (!pixels) {
    error = stbi_failure_reason() ? stbi_failure_reason() : "unknown format";
    return false;
  }
  width = uint32_t(w);
  height = uint32_t(h);
  rgba.assign(pixels, pixels + size_t(w) * size_t(h) * 4);
  stbi_image_free(pixels);
  return true;
}

void decode(ImageData& image) {
  if (image.encoded.empty())
    throw Error("image '" + image.name + "' has no encoded data to decode");
  std::string error;
  if (!decode_rgba(image.encoded.data(), image.encoded.size(), image.width, image.height,
                   image.rgba, error))
    throw Error("image '" + image.name + "' cannot be decoded: " + error);
}

}  // namespace versor
