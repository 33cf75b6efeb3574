// Surface appearance for the Phong model, and the textures it samples.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "versor/math/quaternion.h"

namespace versor {

// The procedural tangent-space normal maps the built-in scenes use.
enum class NormalPattern {
  none,   // the surface's own normal
  bumps,  // a grid of raised domes, `pattern_cells` per UV unit
};

struct TextureRef {
  int32_t texture = -1;  // index into Scene::textures, -1: none
  uint32_t uv_set = 0;   // TEXCOORD_n
};

struct Material {
  std::string name;
  vec3 base_color{0.8f};          // linear RGB (glTF baseColorFactor.rgb)
  float opacity = 1.0f;           // glTF baseColorFactor.a
  TextureRef base_color_texture;  // sRGB
  TextureRef normal_texture;      // tangent-space, glTF conventions (+y up in UV space)
  float normal_scale = 1.0f;      // glTF normalTexture.scale
  float specular = 0.5f;
  float shininess = 32.0f;       // Phong exponent
  float normal_strength = 1.0f;  // scales the procedural pattern's tangential components
  NormalPattern pattern = NormalPattern::none;
  float pattern_cells = 8.0f;
  float checker_contrast =
      0.0f;  // 0: plain colour; up to 1: a UV checkerboard darkens alternate cells
  bool double_sided = false;
};

enum class Filter { nearest, linear };
enum class Wrap { repeat, clamp_to_edge, mirrored_repeat };

struct Sampler {
  Filter mag = Filter::linear;
  Filter min = Filter::linear;
  bool mipmaps = true;
  Wrap wrap_u = Wrap::repeat;
  Wrap wrap_v = Wrap::repeat;
};

// An image as the file stores it (PNG or JPEG bytes) and, once decoded, as 8-bit RGBA pixels.
struct ImageData {
  std::string name;              // the URI or "image N"
  std::vector<uint8_t> encoded;  // the file's bytes; empty when only pixels are known
  uint32_t width = 0, height = 0;
  std::vector<uint8_t> rgba;  // empty until decoded
};

// Decodes image.encoded into image.rgba. Throws versor::Error naming the image on failure.
void decode(ImageData& image);

struct Texture {
  uint32_t image = 0;
  int32_t sampler = -1;  // -1: the glTF default (repeat, linear)
};

}  // namespace versor
