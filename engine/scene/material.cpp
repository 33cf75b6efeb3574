#include "versor/scene/material.h"

namespace versor {

std::array<NamedTexture, kMaterialTextureCount> textures_of(const Material& m) {
  return {NamedTexture{"base colour", &m.base_color_texture},
          NamedTexture{"metallic-roughness", &m.metallic_roughness_texture},
          NamedTexture{"normal", &m.normal_texture},
          NamedTexture{"occlusion", &m.occlusion_texture},
          NamedTexture{"emissive", &m.emissive_texture},
          NamedTexture{"anisotropy", &m.anisotropy_texture}};
}

}  // namespace versor
