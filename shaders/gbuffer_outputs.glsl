// The G-buffer targets both variants share (shared/deferred.h): base colour with the anisotropy
// strength, the surface numbers the lighting needs (metallic, roughness, occlusion, Phong slot),
// the material extensions' layers (gbuffer_layers.glsl) and the emissive light, which goes
// straight into the lit target the lighting pass adds to.
#ifndef VERSOR_GBUFFER_OUTPUTS_GLSL
#define VERSOR_GBUFFER_OUTPUTS_GLSL

#include "gbuffer_layers.glsl"
#include "material_sampling.glsl"
#include "shared/deferred.h"

layout(location = VERSOR_GBUFFER_BASE_COLOR) out vec4 out_base_color;
layout(location = VERSOR_GBUFFER_SURFACE) out vec4 out_surface;
layout(location = VERSOR_GBUFFER_LIT) out vec4 out_lit;
layout(location = VERSOR_GBUFFER_LAYERS) out uvec4 out_layers;

// An unlit material's pixel (its slot VERSOR_UNLIT_SLOT) leaves its base colour in the lit
// target, which the lighting keeps as it is. `clearcoat_normal`: the coat's normal in the frame
// the variant stores (its normal +z).
void write_material_targets(GpuMaterial material, MaterialSample m, vec3 clearcoat_normal) {
  out_layers = pack_layers(GBufferLayers(clearcoat_normal, m.clearcoat, m.dielectric_f0, m.clearcoat_roughness,
                                         m.sheen_color, m.sheen_roughness, m.specular_weight, m.iridescence,
                                         m.iridescence_thickness));
  out_base_color = vec4(m.base_color, m.anisotropy);
  out_surface = vec4(m.metallic, m.roughness, m.occlusion, material.phong.w / 255.0);
  out_lit = vec4(material_unlit(material) ? m.base_color : m.emissive, 1.0);
}

#endif
