// What a texture shows, read on the CPU from the decoded image: the texel a sampler's wrap modes
// select at a texture coordinate, and a scene whose base colour textures are shown unlit (as
// emission) so that a pixel is its texel. With tests/support/uv_oracle.h, the oracle of the
// texture tests.
#pragma once

#include <glm/glm.hpp>

#include <algorithm>
#include <cmath>

#include "versor/gpu/image_file.h"
#include "versor/scene/scene.h"

namespace versor::test {

// Every material's base colour texture shown as emission, nothing lit.
inline Scene unlit(Scene scene) {
  for (Material& m : scene.materials) {
    m.emissive_texture = m.base_color_texture;
    m.emissive = m.base_color_texture.texture >= 0 ? vec3(1.0f) : vec3(0.0f);
    m.base_color = vec3(0.0f);
    m.base_color_texture.texture = -1;
    m.specular = 0.0f;
  }
  scene.lights.clear();
  scene.light.color = vec3(0.0f);
  scene.ambient = vec3(0.0f);
  scene.shading = ShadingModel::phong;
  return scene;
}

// Texel index i of a row or column of n texels under a wrap mode (the Vulkan spec's address
// modes: repeat, clamp to edge, mirrored repeat).
inline int wrap_texel(int i, int n, Wrap wrap) {
  switch (wrap) {
    case Wrap::clamp_to_edge:
      return std::clamp(i, 0, n - 1);
    case Wrap::mirrored_repeat: {
      const int m = ((i % (2 * n)) + 2 * n) % (2 * n);
      return m < n ? m : 2 * n - 1 - m;
    }
    default:
      return ((i % n) + n) % n;
  }
}

struct Texel {
  bool uniform;  // the texels within `radius` agree (filtering changes nothing)
  glm::ivec3 rgb;
};

// radius: in texels, at least the pixel's footprint on the texture, so that neither filtering
// nor the mip level chosen can change what the pixel shows.
inline Texel texel_at(const ImageData& image, vec2 uv, Wrap wrap_u, Wrap wrap_v, int radius = 2) {
  const int w = int(image.width), h = int(image.height);
  const auto at = [&](int x, int y) {
    x = wrap_texel(x, w, wrap_u), y = wrap_texel(y, h, wrap_v);
    const uint8_t* p = &image.rgba[(size_t(y) * image.width + size_t(x)) * 4];
    return glm::ivec3(p[0], p[1], p[2]);
  };
  const int x = int(std::floor(uv.x * float(w))), y = int(std::floor(uv.y * float(h)));
  const glm::ivec3 centre = at(x, y);
  bool uniform = true;
  for (int dy = -radius; dy <= radius; ++dy)
    for (int dx = -radius; dx <= radius; ++dx) {
      const glm::ivec3 d = glm::abs(at(x + dx, y + dy) - centre);
      uniform = uniform && std::max({d.x, d.y, d.z}) <= 3;
    }
  return {uniform, centre};
}

// How many of the compared pixels show the texel the oracle reads (within 6/255 a channel).
struct TexelAgreement {
  int compared = 0, agreeing = 0;

  // Counts pixel (x, y) of `image` against `texel`, where filtering cannot change it.
  void count(const gpu::RgbaImage& image, uint32_t x, uint32_t y, const Texel& texel) {
    if (!texel.uniform) return;
    ++compared;
    const uint8_t* p = image.pixel(x, y);
    const glm::ivec3 d = glm::abs(glm::ivec3(p[0], p[1], p[2]) - texel.rgb);
    if (std::max({d.x, d.y, d.z}) <= 6) ++agreeing;
  }
};

}  // namespace versor::test
