#include "versor/scene/material.h"

namespace versor {

std::array<NamedTexture, kMaterialTextureCount> textures_of(const Material& m) {
  return {NamedTexture{"base colour", &m.base_color_texture},
          NamedTexture{"metallic-roughness", &m.metallic_roughness_texture},
          NamedTexture{"normal", &m.normal_texture},
          NamedTexture{"occlusion", &m.occlusion_texture},
          NamedTexture{"emissive", &m.emissive_texture},
          NamedTexture{"anisotropy", &m.anisotropy_texture},
          NamedTexture{"specular", &m.dielectric.texture},
          NamedTexture{"specular colour", &m.dielectric.color_texture},
          NamedTexture{"clearcoat", &m.clearcoat.texture},
          NamedTexture{"clearcoat roughness", &m.clearcoat.roughness_texture},
          NamedTexture{"clearcoat normal", &m.clearcoat.normal_texture},
          NamedTexture{"sheen colour", &m.sheen.color_texture},
          NamedTexture{"sheen roughness", &m.sheen.roughness_texture},
          NamedTexture{"transmission", &m.transmission.texture},
          NamedTexture{"thickness", &m.volume.thickness_texture},
          NamedTexture{"iridescence", &m.iridescence.texture},
          NamedTexture{"iridescence thickness", &m.iridescence.thickness_texture}};
}

}  // namespace versor
