// Surface appearance: glTF's metallic-roughness material (with alpha, emissive, occlusion,
// KHR_texture_transform and the material extensions: anisotropy, ior and specular, clearcoat,
// sheen, transmission and volume, iridescence, unlit) and the terms of the chapter's Phong model, and the
// textures they sample.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "versor/geometry/mesh.h"
#include "versor/math/quaternion.h"

namespace versor {

// The procedural tangent-space normal maps the built-in scenes use.
enum class NormalPattern {
  none,   // the surface's own normal
  bumps,  // a grid of raised domes, `pattern_cells` per UV unit
};

// How a scene is meant to be shaded: with the chapter's Phong model (the built-in scenes) or with
// glTF 2.0's metallic-roughness BRDF (glTF files).
enum class ShadingModel { phong, pbr };

// glTF alphaMode: opaque ignores the opacity, mask cuts out below alpha_cutoff, blend blends.
enum class AlphaMode { opaque, mask, blend };

// KHR_texture_transform: uv' = offset + rotate(rotation) * (scale * uv), counter-clockwise.
struct TextureTransform {
  vec2 offset{0.0f};
  float rotation = 0.0f;  // radians
  vec2 scale{1.0f};
};

// The highest TEXCOORD_n a texture may sample.
inline constexpr uint32_t kMaxUvSet = uint32_t(kUvSetCount) - 1;

struct TextureRef {
  int32_t texture = -1;  // index into Scene::textures, -1: none
  uint32_t uv_set = 0;   // TEXCOORD_n (KHR_texture_transform's texCoord when it gives one)
  TextureTransform transform;
};

// KHR_materials_ior and KHR_materials_specular: a dielectric's reflectance at normal incidence,
// ((ior - 1) / (ior + 1))^2 tinted by the specular colour (at most 1), and the weight of its
// specular lobe (metals keep their base colour's reflectance: these change dielectrics only).
struct DielectricSpecular {
  float ior = 1.5f;           // KHR_materials_ior (0.04 at normal incidence)
  float factor = 1.0f;        // specularFactor
  TextureRef texture;         // linear: A
  vec3 color{1.0f};           // specularColorFactor, linear, may exceed 1
  TextureRef color_texture;   // sRGB: RGB
};

// KHR_materials_clearcoat: a smooth dielectric layer (IOR 1.5) over the material, with a normal
// of its own in the same tangent frame as the base normal.
struct Clearcoat {
  float factor = 0.0f;            // 0: no coat
  TextureRef texture;             // linear: R
  float roughness = 0.0f;         // perceptual
  TextureRef roughness_texture;   // linear: G
  TextureRef normal_texture;      // tangent space; none: the surface's own (unmapped) normal
  float normal_scale = 1.0f;
};

// KHR_materials_sheen: the retro-reflective layer of cloth (the Charlie distribution), which
// takes its albedo from the layers below it.
struct Sheen {
  vec3 color{0.0f};               // linear; black: no sheen
  TextureRef color_texture;       // sRGB: RGB
  float roughness = 0.0f;         // perceptual
  TextureRef roughness_texture;   // linear: A
};

// KHR_materials_transmission: the share of light passing through the surface (a thin dielectric
// without volume), drawn from the opaque scene behind it; the rest is the base's diffuse lobe.
struct Transmission {
  float factor = 0.0f;  // 0: opaque
  TextureRef texture;   // linear: R
};

// KHR_materials_volume (and KHR_materials_dispersion): the transmitted light travels through a
// medium of `thickness` (in the mesh's units, so scaled with it), absorbed towards
// `attenuation_color` once per `attenuation_distance`, and refracted by the material's ior.
struct Volume {
  float thickness = 0.0f;             // 0: a thin wall
  TextureRef thickness_texture;       // linear: G
  float attenuation_distance = 0.0f;  // world units; 0: no absorption (glTF: +infinity)
  vec3 attenuation_color{1.0f};       // linear
  float dispersion = 0.0f;            // KHR_materials_dispersion: 20 / Abbe number, 0: none
};

// KHR_materials_iridescence: a thin film over the base whose interference colours its specular
// reflection by the angle of view.
struct Iridescence {
  float factor = 0.0f;             // 0: none
  TextureRef texture;              // linear: R
  float ior = 1.3f;                // the film's
  float thickness_min = 100.0f;    // nanometres, where the thickness texture's G is 0
  float thickness_max = 400.0f;    // nanometres, where it is 1 (and without a texture)
  TextureRef thickness_texture;    // linear: G
};

struct Material {
  std::string name;
  vec3 base_color{0.8f};          // linear RGB (glTF baseColorFactor.rgb)
  float opacity = 1.0f;           // glTF baseColorFactor.a
  TextureRef base_color_texture;  // sRGB
  TextureRef normal_texture;      // tangent-space, glTF conventions (+y up in UV space)
  float normal_scale = 1.0f;      // glTF normalTexture.scale
  // Metallic-roughness (glTF pbrMetallicRoughness; the defaults are a rough dielectric, where
  // glTF's are 1 and 1, which the importer sets from the file).
  float metallic = 0.0f;
  float roughness = 0.5f;
  TextureRef metallic_roughness_texture;  // linear: G roughness, B metallic
  TextureRef occlusion_texture;           // linear: R
  float occlusion_strength = 1.0f;
  vec3 emissive{0.0f};          // linear, emissiveFactor times KHR_materials_emissive_strength
  TextureRef emissive_texture;  // sRGB
  AlphaMode alpha_mode = AlphaMode::opaque;
  float alpha_cutoff = 0.5f;
  // KHR_materials_anisotropy: the specular lobe stretched along a direction in the tangent plane.
  float anisotropy_strength = 0.0f;  // 0: isotropic
  float anisotropy_rotation = 0.0f;  // radians, counter-clockwise from the tangent
  TextureRef anisotropy_texture;     // linear: RG direction in [-1, 1], B strength
  DielectricSpecular dielectric;     // KHR_materials_ior, KHR_materials_specular
  Clearcoat clearcoat;               // KHR_materials_clearcoat
  Sheen sheen;                       // KHR_materials_sheen
  Transmission transmission;         // KHR_materials_transmission
  Volume volume;                     // KHR_materials_volume, KHR_materials_dispersion
  Iridescence iridescence;           // KHR_materials_iridescence
  // The chapter's Phong model.
  float specular = 0.5f;
  float shininess = 32.0f;       // Phong exponent
  float normal_strength = 1.0f;  // scales the procedural pattern's tangential components
  NormalPattern pattern = NormalPattern::none;
  float pattern_cells = 8.0f;
  float checker_contrast =
      0.0f;  // 0: plain colour; up to 1: a UV checkerboard darkens alternate cells
  bool double_sided = false;
  // KHR_materials_unlit: drawn in its base colour (factor x texture x COLOR_0) as it is, with no
  // light, shadow or environment (emissive and occlusion unused too).
  bool unlit = false;
};

// A material's textures with their names, in the order of the shaders' VERSOR_TEXTURE_*
// (shaders/shared/material.h): base colour, metallic-roughness, normal, occlusion, emissive,
// anisotropy, specular, specular colour, clearcoat, clearcoat roughness, clearcoat normal, sheen
// colour, sheen roughness, transmission, thickness, iridescence, iridescence thickness.
struct NamedTexture {
  const char* name;
  const TextureRef* ref;
};
inline constexpr size_t kMaterialTextureCount = 17;
std::array<NamedTexture, kMaterialTextureCount> textures_of(const Material& material);

enum class Filter { nearest, linear };
enum class Wrap { repeat, clamp_to_edge, mirrored_repeat };

struct Sampler {
  Filter mag = Filter::linear;
  Filter min = Filter::linear;
  bool mipmaps = true;          // minification reads the mip chain (glTF *_MIPMAP_* filters)
  Filter mip = Filter::linear;  // between mip levels: *_MIPMAP_NEAREST or *_MIPMAP_LINEAR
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
