#version 460
#extension GL_GOOGLE_include_directive : require

// Reference pipeline, fragment stage: the TBN matrix rebuilt from the interpolated normal and
// tangent (section 2.5.1's "more costly" construction), the normal map brought to world space,
// and the same shading as the quaternion path, lit in world space.

#include "draw_inputs.glsl"
#include "material_shading.glsl"
#include "tbn_frame.glsl"
#define VERSOR_SHADOW_MATRICES
#include "shadows.glsl"
#include "shared/varyings.h"

VERSOR_TBN_VARYINGS(VERSOR_VARYING_IN)
layout(location = 0) out vec4 out_color;

void main() {
  GpuMaterial material = materials[draw.material_index];
  MaterialSample m = sample_material(material, in_uv, in_uv23, in_color);
  float opacity = apply_alpha_mode(material, m.opacity);
  mat3 tbn = tbn_matrix(in_normal, in_tangent);
  vec3 n = tbn_mapped_normal(tbn, m.normal);
  vec3 t = m.anisotropy > 0.0 ? normalize(tbn * anisotropy_tangent_space(m.anisotropy_direction, m.normal)) : tbn[0];
  ShadingInputs s = shading_inputs(material, m, t);
  uint model = view.shading.x;
  vec3 v = normalize(toward_eye(view, in_world));
  vec3 color = shade_ambient(view, s, n, v, t) + m.emissive;
  float view_distance = shadow_view_distance(view, in_world);
  // The lights with shadow views first, then the others without lookups (shadowed_light_end).
  uint shadowed = min(shadowed_light_end(), view.counts.y);
  for (uint i = 0; i < shadowed; ++i) {
    GpuLight light = lights[i];
    vec3 l = normalize(to_light(light, in_world));
    vec3 radiance = light.color.rgb * light_attenuation(light, in_world) *
                    light_shadow(light, in_world, n, view_distance);
    color += shade_light(model, s, n, l, v, radiance);
  }
  for (uint i = shadowed; i < view.counts.y; ++i) {
    GpuLight light = lights[i];
    vec3 l = normalize(to_light(light, in_world));
    color += shade_light(model, s, n, l, v, light.color.rgb * light_attenuation(light, in_world));
  }
  out_color = vec4(color, opacity);  // opacity 1 unless the material blends
}
