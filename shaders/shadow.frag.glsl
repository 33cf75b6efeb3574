#version 460
#extension GL_GOOGLE_include_directive : require

// Shadow pass, fragment stage, for alpha-masked casters only (the others have none): cuts their
// shadows where the base colour's alpha is below the cutoff, as the lit passes cut the surface.

#include "draw_inputs.glsl"
#include "material_sampling.glsl"
#include "shared/varyings.h"

VERSOR_SHADOW_VARYINGS(VERSOR_VARYING_IN)

void main() {
  GpuMaterial material = materials[draw.material_index];
  float alpha = material.base_color.a * in_color.a;
  if (has_texture(material, VERSOR_TEXTURE_BASE_COLOR))
    alpha *= sample_material_texture(material, VERSOR_TEXTURE_BASE_COLOR, material_uv(in_uv, in_uv23)).a;
  if (alpha < material.emissive.a) discard;
}
