// From a material sample to the shading inputs, and the alpha rules every pass that draws a
// material keeps (glTF alphaMode): MASK discards below the cutoff, OPAQUE ignores the opacity.
#ifndef VERSOR_MATERIAL_SHADING_GLSL
#define VERSOR_MATERIAL_SHADING_GLSL

#include "material_sampling.glsl"
#include "shading.glsl"

// `anisotropy_tangent`: the sample's anisotropy direction in the space the pass lights in.
ShadingInputs shading_inputs(GpuMaterial material, MaterialSample m, vec3 anisotropy_tangent) {
  return ShadingInputs(m.base_color, m.metallic, m.roughness, m.occlusion, material.phong.x, material.phong.y,
                       m.anisotropy, anisotropy_tangent);
}

// The fragment's opacity after alphaMode; discards masked-out fragments.
float apply_alpha_mode(GpuMaterial material, float opacity) {
  if (material.flags.y == VERSOR_ALPHA_MASK) {
    if (opacity < material.emissive.a) discard;
    return 1.0;
  }
  return material.flags.y == VERSOR_ALPHA_BLEND ? opacity : 1.0;
}

#endif
