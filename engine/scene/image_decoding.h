// The image formats glTF textures come in, as 8-bit RGBA: PNG and JPEG (stb_image) and WebP
// (EXT_texture_webp, libwebp). KTX2 (KHR_texture_basisu) is recognized but not decoded: no Basis
// Universal transcoder is among Debian 12's packages (docs/materials.md).
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace versor {

// The bytes begin as a KTX2 file does.
bool is_ktx2(const uint8_t* bytes, size_t size);

// Decodes `bytes` into width x height RGBA pixels. Returns false with `error` saying why (the
// format, or what the decoder reports) when it cannot.
bool decode_rgba(const uint8_t* bytes, size_t size, uint32_t& width, uint32_t& height,
                 std::vector<uint8_t>& rgba, std::string& error);

}  // namespace versor
