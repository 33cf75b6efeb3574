// From a material sample to the shading inputs, and the alpha rules every pass that draws a
// material keeps (glTF alphaMode): MASK discards below the cutoff, OPAQUE ignores the opacity.
#ifndef VERSOR_MATERIAL_SHADING_GLSL
#define VERSOR_MATERIAL_SHADING_GLSL

#include "material_sampling.glsl"
#include "shading.glsl"

// `anisotropy_tangent`, `clearcoat_normal`: the sample's anisotropy direction and clearcoat normal
// in the space the pass lights in; `world_scale`: the instance's, which scales the volume's
// thickness.
ShadingInputs shading_inputs(GpuMaterial material, MaterialSample m, vec3 anisotropy_tangent, vec3 clearcoat_normal,
                             float world_scale) {
  return ShadingInputs(m.base_color, m.metallic, m.roughness, m.occlusion, material.phong.x, material.phong.y,
                       m.anisotropy, anisotropy_tangent, m.dielectric_f0, m.specular_weight, clearcoat_normal,
                       m.clearcoat, m.sheen_color, m.clearcoat_roughness, m.sheen_roughness, m.transmission,
                       m.thickness * world_scale, material.volume.rgb, material.transmission.z, material.volume.a,
                       material.transmission.w, m.iridescence, m.iridescence_thickness, material.iridescence.y);
}

// The same inputs with the clearcoat normal in another space (the ambient light's world space,
// where a pass lights in tangent space).
ShadingInputs with_clearcoat_normal(ShadingInputs s, vec3 clearcoat_normal) {
  s.clearcoat_normal = clearcoat_normal;
  return s;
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
