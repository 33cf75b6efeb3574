// What a material gives a fragment, the same for every pass: the tangent-space normal (the normal
// texture or the procedural pattern), the base colour and opacity, metallic, roughness, occlusion
// and emissive, the anisotropy strength and direction, the layers (dielectric reflectance,
// clearcoat, sheen, transmission and volume, iridescence), each texture through its
// KHR_texture_transform, on the UV set it names: uv01 holds TEXCOORD_0 and _1, uv23 TEXCOORD_2
// and _3.
#ifndef VERSOR_MATERIAL_SAMPLING_GLSL
#define VERSOR_MATERIAL_SAMPLING_GLSL

#include "draw_inputs.glsl"
#include "normal_pattern.glsl"
#include "shared/material.h"

// KHR_materials_unlit: the material is drawn in its base colour, unlit.
bool material_unlit(GpuMaterial material) { return material.flags.z != 0u; }

struct MaterialSample {
  vec3 base_color;  // linear
  float opacity;
  vec3 normal;      // tangent space, unit
  float metallic;
  vec3 emissive;    // linear radiance
  float roughness;  // perceptual (glTF), alpha = roughness^2
  float occlusion;  // 1: unoccluded, strength applied
  vec2 anisotropy_direction;  // tangent space (x along TANGENT), unit, rotation applied
  float anisotropy;           // strength in [0, 1], 0: isotropic
  vec3 dielectric_f0;         // KHR_materials_ior and _specular: reflectance at normal incidence
  float specular_weight;      // KHR_materials_specular's factor
  vec3 clearcoat_normal;      // tangent space, unit (the unmapped (0, 0, 1) without a texture)
  float clearcoat;            // KHR_materials_clearcoat's factor, 0: no coat
  vec3 sheen_color;           // KHR_materials_sheen, linear, black: no sheen
  float clearcoat_roughness;  // perceptual
  float sheen_roughness;      // perceptual
  float transmission;         // KHR_materials_transmission's factor, 0: opaque
  float thickness;            // KHR_materials_volume, in the mesh's units
  float iridescence;          // KHR_materials_iridescence's factor, 0: none
  float iridescence_thickness;  // the film's, nanometres
};

bool has_texture(GpuMaterial material, int slot) { return (material.flags.x & (1u << slot)) != 0u; }

// Texture coordinates with their screen-space derivatives, set n at index n.
struct MaterialUv {
  vec2 uv[4];
  vec2 dx[4];
  vec2 dy[4];
};

// Taken where control flow is uniform, from the interpolated coordinates alone.
MaterialUv material_uv(vec4 uv01, vec4 uv23) {
  vec4 dx01 = dFdx(uv01), dy01 = dFdy(uv01), dx23 = dFdx(uv23), dy23 = dFdy(uv23);
  return MaterialUv(vec2[4](uv01.xy, uv01.zw, uv23.xy, uv23.zw),
                    vec2[4](dx01.xy, dx01.zw, dx23.xy, dx23.zw),
                    vec2[4](dy01.xy, dy01.zw, dy23.xy, dy23.zw));
}

// KHR_texture_transform's linear part: rotate(rotation) * (scale * v), counter-clockwise.
vec2 transform_linear(GpuTextureTransform t, vec2 v) {
  v *= t.offset_scale.zw;
  float c = t.rotation_set.x, s = t.rotation_set.y;
  return vec2(c * v.x + s * v.y, -s * v.x + c * v.y);
}

// Samples texture `slot` through its KHR_texture_transform. The derivatives are transformed
// with the coordinates and passed explicitly: implicit ones would be taken from neighbouring
// (helper) invocations, whose reads of the material buffer a driver may leave at zero.
// `slot` is a constant wherever this is called, so the switch costs nothing.
vec4 sample_material_texture(GpuMaterial material, int slot, MaterialUv uv) {
  GpuTextureTransform t = material.textures[slot];
  int set = clamp(int(t.rotation_set.z + 0.5), 0, 3);
  vec2 at = t.offset_scale.xy + transform_linear(t, uv.uv[set]);
  vec2 dx = transform_linear(t, uv.dx[set]);
  vec2 dy = transform_linear(t, uv.dy[set]);
  switch (slot) {
    case VERSOR_TEXTURE_BASE_COLOR: return textureGrad(base_color_texture, at, dx, dy);
    case VERSOR_TEXTURE_METALLIC_ROUGHNESS: return textureGrad(metallic_roughness_texture, at, dx, dy);
    case VERSOR_TEXTURE_NORMAL: return textureGrad(normal_texture, at, dx, dy);
    case VERSOR_TEXTURE_OCCLUSION: return textureGrad(occlusion_texture, at, dx, dy);
    case VERSOR_TEXTURE_ANISOTROPY: return textureGrad(anisotropy_texture, at, dx, dy);
    case VERSOR_TEXTURE_SPECULAR: return textureGrad(specular_texture, at, dx, dy);
    case VERSOR_TEXTURE_SPECULAR_COLOR: return textureGrad(specular_color_texture, at, dx, dy);
    case VERSOR_TEXTURE_CLEARCOAT: return textureGrad(clearcoat_texture, at, dx, dy);
    case VERSOR_TEXTURE_CLEARCOAT_ROUGHNESS: return textureGrad(clearcoat_roughness_texture, at, dx, dy);
    case VERSOR_TEXTURE_CLEARCOAT_NORMAL: return textureGrad(clearcoat_normal_texture, at, dx, dy);
    case VERSOR_TEXTURE_SHEEN_COLOR: return textureGrad(sheen_color_texture, at, dx, dy);
    case VERSOR_TEXTURE_SHEEN_ROUGHNESS: return textureGrad(sheen_roughness_texture, at, dx, dy);
    case VERSOR_TEXTURE_TRANSMISSION: return textureGrad(transmission_texture, at, dx, dy);
    case VERSOR_TEXTURE_THICKNESS: return textureGrad(thickness_texture, at, dx, dy);
    case VERSOR_TEXTURE_IRIDESCENCE: return textureGrad(iridescence_texture, at, dx, dy);
    case VERSOR_TEXTURE_IRIDESCENCE_THICKNESS: return textureGrad(iridescence_thickness_texture, at, dx, dy);
    default: return textureGrad(emissive_texture, at, dx, dy);
  }
}

// glTF: texel * 2 - 1, x and y scaled by normalTexture.scale, then normalized.
vec3 material_tangent_normal(GpuMaterial material, MaterialUv uv) {
  if (has_texture(material, VERSOR_TEXTURE_NORMAL)) {
    vec3 texel = sample_material_texture(material, VERSOR_TEXTURE_NORMAL, uv).xyz * 2.0 - 1.0;
    return normalize(texel * vec3(material.surface.w, material.surface.w, 1.0));
  }
  return pattern_normal(material, uv.uv[0]);
}

// The layers' numbers (factors times textures): KHR_materials_ior and _specular, clearcoat,
// sheen. Layers a material does not have cost no texture reads.
void sample_layers(GpuMaterial material, MaterialUv uv, inout MaterialSample m) {
  m.dielectric_f0 = material.specular.rgb;
  m.specular_weight = material.specular.a;
  if (has_texture(material, VERSOR_TEXTURE_SPECULAR))
    m.specular_weight *= sample_material_texture(material, VERSOR_TEXTURE_SPECULAR, uv).a;
  if (has_texture(material, VERSOR_TEXTURE_SPECULAR_COLOR))
    m.dielectric_f0 *= sample_material_texture(material, VERSOR_TEXTURE_SPECULAR_COLOR, uv).rgb;
  m.dielectric_f0 = min(m.dielectric_f0, vec3(1.0));
  m.clearcoat = material.clearcoat.x;
  m.clearcoat_roughness = material.clearcoat.y;
  m.clearcoat_normal = vec3(0.0, 0.0, 1.0);
  if (m.clearcoat > 0.0) {
    if (has_texture(material, VERSOR_TEXTURE_CLEARCOAT))
      m.clearcoat *= sample_material_texture(material, VERSOR_TEXTURE_CLEARCOAT, uv).r;
    if (has_texture(material, VERSOR_TEXTURE_CLEARCOAT_ROUGHNESS))
      m.clearcoat_roughness *= sample_material_texture(material, VERSOR_TEXTURE_CLEARCOAT_ROUGHNESS, uv).g;
    if (has_texture(material, VERSOR_TEXTURE_CLEARCOAT_NORMAL)) {
      vec3 texel = sample_material_texture(material, VERSOR_TEXTURE_CLEARCOAT_NORMAL, uv).xyz * 2.0 - 1.0;
      m.clearcoat_normal = normalize(texel * vec3(material.clearcoat.z, material.clearcoat.z, 1.0));
    }
  }
  m.transmission = material.transmission.x;
  m.thickness = material.transmission.y;
  if (m.transmission > 0.0) {
    if (has_texture(material, VERSOR_TEXTURE_TRANSMISSION))
      m.transmission *= sample_material_texture(material, VERSOR_TEXTURE_TRANSMISSION, uv).r;
    if (has_texture(material, VERSOR_TEXTURE_THICKNESS))
      m.thickness *= sample_material_texture(material, VERSOR_TEXTURE_THICKNESS, uv).g;
  }
  m.iridescence = material.iridescence.x;
  m.iridescence_thickness = material.iridescence.w;
  if (m.iridescence > 0.0) {
    if (has_texture(material, VERSOR_TEXTURE_IRIDESCENCE))
      m.iridescence *= sample_material_texture(material, VERSOR_TEXTURE_IRIDESCENCE, uv).r;
    if (has_texture(material, VERSOR_TEXTURE_IRIDESCENCE_THICKNESS))
      m.iridescence_thickness = mix(material.iridescence.z, material.iridescence.w,
                                    sample_material_texture(material, VERSOR_TEXTURE_IRIDESCENCE_THICKNESS, uv).g);
  }
  m.sheen_color = material.sheen.rgb;
  m.sheen_roughness = material.sheen.a;
  if (any(greaterThan(m.sheen_color, vec3(0.0)))) {
    if (has_texture(material, VERSOR_TEXTURE_SHEEN_COLOR))
      m.sheen_color *= sample_material_texture(material, VERSOR_TEXTURE_SHEEN_COLOR, uv).rgb;
    if (has_texture(material, VERSOR_TEXTURE_SHEEN_ROUGHNESS))
      m.sheen_roughness *= sample_material_texture(material, VERSOR_TEXTURE_SHEEN_ROUGHNESS, uv).a;
  }
}

// `vertex_color`: the interpolated COLOR_0 (white without one).
MaterialSample sample_material(GpuMaterial material, vec4 uv01, vec4 uv23, vec4 vertex_color) {
  MaterialUv uv = material_uv(uv01, uv23);
  MaterialSample m;
  vec4 base = material.base_color * vertex_color * vec4(vec3(pattern_checker(material, uv01.xy)), 1.0);
  if (has_texture(material, VERSOR_TEXTURE_BASE_COLOR))
    base *= sample_material_texture(material, VERSOR_TEXTURE_BASE_COLOR, uv);
  m.base_color = base.rgb;
  m.opacity = base.a;
  m.normal = material_tangent_normal(material, uv);
  m.metallic = material.surface.x;
  m.roughness = material.surface.y;
  if (has_texture(material, VERSOR_TEXTURE_METALLIC_ROUGHNESS)) {
    vec4 texel = sample_material_texture(material, VERSOR_TEXTURE_METALLIC_ROUGHNESS, uv);
    m.roughness *= texel.g;
    m.metallic *= texel.b;
  }
  m.occlusion = 1.0;
  if (has_texture(material, VERSOR_TEXTURE_OCCLUSION)) {
    float texel = sample_material_texture(material, VERSOR_TEXTURE_OCCLUSION, uv).r;
    m.occlusion = 1.0 + material.surface.z * (texel - 1.0);
  }
  m.emissive = material.emissive.rgb;
  if (has_texture(material, VERSOR_TEXTURE_EMISSIVE))
    m.emissive *= sample_material_texture(material, VERSOR_TEXTURE_EMISSIVE, uv).rgb;
  // KHR_materials_anisotropy: the texture's direction (default +x) rotated counter-clockwise;
  // isotropic materials (strength 0, the most) skip it.
  m.anisotropy = material.anisotropy.x;
  m.anisotropy_direction = vec2(1.0, 0.0);
  if (m.anisotropy > 0.0) {
    vec2 direction = vec2(1.0, 0.0);
    if (has_texture(material, VERSOR_TEXTURE_ANISOTROPY)) {
      vec3 texel = sample_material_texture(material, VERSOR_TEXTURE_ANISOTROPY, uv).rgb;
      vec2 d = texel.rg * 2.0 - 1.0;
      if (dot(d, d) > 1e-8) direction = normalize(d);
      m.anisotropy *= texel.b;
    }
    float c = material.anisotropy.y, s = material.anisotropy.z;
    m.anisotropy_direction = vec2(c * direction.x - s * direction.y, s * direction.x + c * direction.y);
  }
  sample_layers(material, uv, m);
  return m;
}

#endif
