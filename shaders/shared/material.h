// A material as every mesh pass reads it (engine/render/resources/material_upload.cpp writes it from
// versor::Material): glTF metallic-roughness factors and textures, the Phong terms of the
// chapter's model, the procedural patterns of the built-in scenes, alpha, KHR_materials_anisotropy,
// and per texture its KHR_texture_transform and UV set.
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
#define VERSOR_TEXTURE_COUNT 6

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
  X(VERSOR_TEXTURE_ANISOTROPY, sampled_image, fragment, , sampler2D, anisotropy_texture)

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
  GpuTextureTransform textures[VERSOR_TEXTURE_COUNT];
};
VERSOR_CHECK_OFFSET(GpuMaterial, textures, 112);
VERSOR_CHECK_LAYOUT(GpuMaterial, 112 + VERSOR_TEXTURE_COUNT * 32);

VERSOR_SHARED_END

#endif
