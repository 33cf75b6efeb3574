// 8-bit RGBA images in memory and as PNG files (stb_image / stb_image_write).
#pragma once

#include <cstdint>
#include <filesystem>
#include <vector>

namespace versor::gpu {

struct RgbaImage {
  uint32_t width = 0;
  uint32_t height = 0;
  std::vector<uint8_t> pixels;  // row-major, top row first, 4 bytes per pixel

  uint8_t* pixel(uint32_t x, uint32_t y) { return &pixels[(size_t(y) * width + x) * 4]; }
  const uint8_t* pixel(uint32_t x, uint32_t y) const {
    return &pixels[(size_t(y) * width + x) * 4];
  }
};

// Writes a PNG (the bytes as they are: an sRGB-encoded image stays sRGB). Creates missing parent
// directories. Throws versor::Error naming the file on failure.
void write_png(const std::filesystem::path& file, const RgbaImage& image);

// Reads any image stb_image understands as 8-bit RGBA. Throws versor::Error naming the file and
// the reason on failure.
RgbaImage read_png(const std::filesystem::path& file);

}  // namespace versor::gpu
