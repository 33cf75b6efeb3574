// A material as every mesh pass reads it (engine/render/resources/material_upload.cpp writes it from
// versor::Material): glTF metallic-roughness factors and textures, the Phong terms of the
// chapter's model, the procedural patterns of the built-in scenes, alpha, the material extensions
// (anisotropy, ior and specular, clearcoat, sheen, transmission and volume, iridescence, unlit), and per texture its
// KHR_texture_transform and UV set.
#ifndef VERSOR_SHARED_MATERIAL_H
#define VERSOR_SHARED_MATERIAL_H

#include "prelude.h"

// The textures a material samples: indices into GpuMaterial.textures and bits of
// GpuMaterial.flags.x.
#define VERSOR_TEXTURE_BASE_COLOR 0          // sRGB
#define VERSOR_TEXTURE_METALLIC_ROUGHNESS 1  // linear: G roughness, B metallic
#define VERSOR_TEXTURE_NORMAL 2              // linear, tangent space
#define VERSOR_TEXTURE_OCCLUSION 3           // linear: R
#define VERSOR_TEXTURE_EMISSIVE 4            // sRGB
#define VERSOR_TEXTURE_ANISOTROPY 5          // linear: RG direction, B strength
#define VERSOR_TEXTURE_SPECULAR 6            // linear: A specular factor (KHR_materials_specular)
#define VERSOR_TEXTURE_SPECULAR_COLOR 7      // sRGB: RGB specular colour
#define VERSOR_TEXTURE_CLEARCOAT 8           // linear: R clearcoat factor (KHR_materials_clearcoat)
#define VERSOR_TEXTURE_CLEARCOAT_ROUGHNESS 9  // linear: G clearcoat roughness
#define VERSOR_TEXTURE_CLEARCOAT_NORMAL 10   // linear, tangent space
#define VERSOR_TEXTURE_SHEEN_COLOR 11        // sRGB: RGB (KHR_materials_sheen)
#define VERSOR_TEXTURE_SHEEN_ROUGHNESS 12    // linear: A
#define VERSOR_TEXTURE_TRANSMISSION 13       // linear: R (KHR_materials_transmission)
#define VERSOR_TEXTURE_THICKNESS 14          // linear: G (KHR_materials_volume)
#define VERSOR_TEXTURE_IRIDESCENCE 15        // linear: R (KHR_materials_iridescence)
#define VERSOR_TEXTURE_IRIDESCENCE_THICKNESS 16  // linear: G
#define VERSOR_TEXTURE_COUNT 17

// A draw's material textures are set 1 of its layout, written once per material
// (engine/render/resources/scene_textures.cpp), each texture at binding VERSOR_TEXTURE_*; the
// pushed set 0 holds what changes between frames and draws (shared/draw.h).
#define VERSOR_MATERIAL_SET 1
#define VERSOR_MATERIAL_TEXTURE_BINDINGS(X) \
  X(VERSOR_TEXTURE_BASE_COLOR, sampled_image, fragment, , sampler2D, base_color_texture) \
  X(VERSOR_TEXTURE_METALLIC_ROUGHNESS, sampled_image, fragment, , sampler2D, metallic_roughness_texture) \
  X(VERSOR_TEXTURE_NORMAL, sampled_image, fragment, , sampler2D, normal_texture) \
  X(VERSOR_TEXTURE_OCCLUSION, sampled_image, fragment, , sampler2D, occlusion_texture) \
  X(VERSOR_TEXTURE_EMISSIVE, sampled_image, fragment, , sampler2D, emissive_texture) \
  X(VERSOR_TEXTURE_ANISOTROPY, sampled_image, fragment, , sampler2D, anisotropy_texture) \
  X(VERSOR_TEXTURE_SPECULAR, sampled_image, fragment, , sampler2D, specular_texture) \
  X(VERSOR_TEXTURE_SPECULAR_COLOR, sampled_image, fragment, , sampler2D, specular_color_texture) \
  X(VERSOR_TEXTURE_CLEARCOAT, sampled_image, fragment, , sampler2D, clearcoat_texture) \
  X(VERSOR_TEXTURE_CLEARCOAT_ROUGHNESS, sampled_image, fragment, , sampler2D, clearcoat_roughness_texture) \
  X(VERSOR_TEXTURE_CLEARCOAT_NORMAL, sampled_image, fragment, , sampler2D, clearcoat_normal_texture) \
  X(VERSOR_TEXTURE_SHEEN_COLOR, sampled_image, fragment, , sampler2D, sheen_color_texture) \
  X(VERSOR_TEXTURE_SHEEN_ROUGHNESS, sampled_image, fragment, , sampler2D, sheen_roughness_texture) \
  X(VERSOR_TEXTURE_TRANSMISSION, sampled_image, fragment, , sampler2D, transmission_texture) \
  X(VERSOR_TEXTURE_THICKNESS, sampled_image, fragment, , sampler2D, thickness_texture) \
  X(VERSOR_TEXTURE_IRIDESCENCE, sampled_image, fragment, , sampler2D, iridescence_texture) \
  X(VERSOR_TEXTURE_IRIDESCENCE_THICKNESS, sampled_image, fragment, , sampler2D, iridescence_thickness_texture)

// GpuMaterial.pattern.x values.
#define VERSOR_PATTERN_NONE 0
#define VERSOR_PATTERN_BUMPS 1  // procedural tangent-space normal map: a grid of raised domes

// GpuMaterial.flags.y values (glTF alphaMode).
#define VERSOR_ALPHA_OPAQUE 0
#define VERSOR_ALPHA_MASK 1
#define VERSOR_ALPHA_BLEND 2

VERSOR_SHARED_BEGIN

// KHR_texture_transform: uv' = offset + rotate(rotation) * (scale * uv), on the UV set `uv_set`.
struct GpuTextureTransform {
  vec4 offset_scale;  // xy: offset, zw: scale
  vec4 rotation_set;  // x: cos(rotation), y: sin(rotation), z: UV set, w: unused
};
VERSOR_CHECK_LAYOUT(GpuTextureTransform, 32);

struct GpuMaterial {
  vec4 base_color;  // linear RGB, a: opacity (glTF baseColorFactor)
  vec4 emissive;    // rgb: emissiveFactor x KHR_materials_emissive_strength, a: alphaCutoff
  vec4 surface;     // x: metallic, y: roughness, z: occlusion strength, w: normal scale
  vec4 phong;       // x: specular strength, y: Phong exponent, z: pattern strength,
                    // w: the deferred G-buffer's shading slot for (x, y)
  vec4 pattern;     // x: VERSOR_PATTERN_*, y: pattern cells per UV unit, z: checker contrast
  uvec4 flags;      // x: 1 << VERSOR_TEXTURE_* for each texture present, y: VERSOR_ALPHA_*,
                    // z: 1 when unlit (KHR_materials_unlit)
  vec4 anisotropy;  // x: strength in [0, 1] (0: isotropic), y: cos(rotation), z: sin(rotation)
  vec4 specular;    // rgb: specularColorFactor times ((ior - 1) / (ior + 1))^2, a: specularFactor
  vec4 clearcoat;   // x: factor (0: none), y: roughness, z: normal scale
  vec4 sheen;       // rgb: colour (black: none), a: roughness
  vec4 transmission;  // x: factor (0: opaque), y: thickness (mesh units), z: attenuation distance
                      // (0: none), w: dispersion
  vec4 volume;        // rgb: attenuation colour, a: ior
  vec4 iridescence;   // x: factor (0: none), y: film ior, z, w: thickness minimum and maximum (nm)
  GpuTextureTransform textures[VERSOR_TEXTURE_COUNT];
};
VERSOR_CHECK_OFFSET(GpuMaterial, textures, 208);
VERSOR_CHECK_LAYOUT(GpuMaterial, 208 + VERSOR_TEXTURE_COUNT * 32);

VERSOR_SHARED_END

#endif
