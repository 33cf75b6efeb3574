#include "versor/render/resources/material_upload.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <tuple>

#include "shared/deferred.h"

namespace versor::render {

namespace {

shader::GpuTextureTransform to_gpu(const TextureRef& ref) {
  const TextureTransform& t = ref.transform;
  return shader::GpuTextureTransform{
      vec4(t.offset, t.scale),
      vec4(std::cos(t.rotation), std::sin(t.rotation), float(ref.uv_set), 0.0f)};
}

uint32_t alpha_mode(AlphaMode mode) {
  switch (mode) {
    case AlphaMode::mask:
      return VERSOR_ALPHA_MASK;
    case AlphaMode::blend:
      return VERSOR_ALPHA_BLEND;
    default:
      return VERSOR_ALPHA_OPAQUE;
  }
}

}  // namespace

shader::GpuMaterial to_gpu(const Material& m) {
  shader::GpuMaterial g{};
  g.base_color = vec4(m.base_color, m.opacity);
  g.emissive = vec4(m.emissive, m.alpha_cutoff);
  g.surface = vec4(m.metallic, m.roughness, m.occlusion_strength, m.normal_scale);
  g.phong = vec4(m.specular, m.shininess, m.normal_strength, 0.0f);
  const float pattern =
      m.pattern == NormalPattern::bumps ? float(VERSOR_PATTERN_BUMPS) : float(VERSOR_PATTERN_NONE);
  g.pattern = vec4(pattern, m.pattern_cells, m.checker_contrast, 0.0f);
  const auto refs = textures_of(m);  // in VERSOR_TEXTURE_* order
  static_assert(refs.size() == VERSOR_TEXTURE_COUNT && VERSOR_TEXTURE_IRIDESCENCE_THICKNESS == 16);
  uint32_t present = 0;
  for (uint32_t t = 0; t < VERSOR_TEXTURE_COUNT; ++t) {
    if (refs[t].ref->texture >= 0) present |= 1u << t;
    g.textures[t] = to_gpu(*refs[t].ref);
  }
  g.flags = glm::uvec4(present, alpha_mode(m.alpha_mode), m.unlit ? 1u : 0u, 0);
  g.anisotropy = vec4(std::clamp(m.anisotropy_strength, 0.0f, 1.0f),
                      std::cos(m.anisotropy_rotation), std::sin(m.anisotropy_rotation), 0.0f);
  // KHR_materials_ior: the dielectric's reflectance at normal incidence; ior 1.5 gives 0.04.
  const float r = (m.dielectric.ior - 1.0f) / (m.dielectric.ior + 1.0f);
  g.specular = vec4(m.dielectric.color * (r * r), m.dielectric.factor);
  g.clearcoat = vec4(std::clamp(m.clearcoat.factor, 0.0f, 1.0f),
                     std::clamp(m.clearcoat.roughness, 0.0f, 1.0f), m.clearcoat.normal_scale, 0.0f);
  g.sheen = vec4(glm::max(m.sheen.color, vec3(0.0f)), std::clamp(m.sheen.roughness, 0.0f, 1.0f));
  g.transmission = vec4(std::clamp(m.transmission.factor, 0.0f, 1.0f), std::max(m.volume.thickness, 0.0f),
                        std::max(m.volume.attenuation_distance, 0.0f), std::max(m.volume.dispersion, 0.0f));
  g.volume = vec4(glm::clamp(m.volume.attenuation_color, vec3(0.0f), vec3(1.0f)), m.dielectric.ior);
  g.iridescence = vec4(std::clamp(m.iridescence.factor, 0.0f, 1.0f), m.iridescence.ior,
                       std::max(m.iridescence.thickness_min, 0.0f), std::max(m.iridescence.thickness_max, 0.0f));
  return g;
}

MaterialTable material_table(const Scene& scene) {
  MaterialTable table;
  // What the deferred lighting reads per material rather than per pixel: the Phong pair and the
  // iridescence film's ior.
  std::map<std::tuple<float, float, float>, uint32_t> slots;
  for (const Material& m : scene.materials) {
    auto [it, inserted] =
        slots.try_emplace({m.specular, m.shininess, m.iridescence.ior}, uint32_t(slots.size()));
    if (inserted) table.shading_slots.emplace_back(m.specular, m.shininess, m.iridescence.ior, 0.0f);
    table.materials.push_back(to_gpu(m));
    table.materials.back().phong.w =
        float(m.unlit ? VERSOR_UNLIT_SLOT : std::min<uint32_t>(it->second, VERSOR_UNLIT_SLOT - 1));
  }
  return table;
}

}  // namespace versor::render
