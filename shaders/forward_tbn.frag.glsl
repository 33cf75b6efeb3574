#version 460
#extension GL_GOOGLE_include_directive : require

// Reference pipeline, fragment stage: the TBN matrix rebuilt from the interpolated normal and
// tangent (section 2.5.1's "more costly" construction), the normal map brought to world space,
// and the same shading as the quaternion path, lit in world space.

#include "draw_inputs.glsl"
#include "material_shading.glsl"
#include "transmission.glsl"
#include "tbn_frame.glsl"
#define VERSOR_SHADOW_MATRICES
#define VERSOR_MATRIX_PROJECTION  // transmission.glsl: no quaternion code
#include "shadows.glsl"
#include "light_list.glsl"
#include "shared/varyings.h"
#include "tone_mapping.glsl"

VERSOR_TBN_VARYINGS(VERSOR_VARYING_IN)
layout(location = 0) out vec4 out_color;

void main() {
  GpuMaterial material = materials[draw.material_index];
  MaterialSample m = sample_material(material, in_uv, in_uv23, in_color);
  float opacity = apply_alpha_mode(material, m.opacity);
  mat3 tbn = tbn_matrix(in_normal, in_tangent);
  vec3 n = tbn_mapped_normal(tbn, m.normal);
  vec3 t = m.anisotropy > 0.0 ? normalize(tbn * anisotropy_tangent_space(m.anisotropy_direction, m.normal)) : tbn[0];
  ShadingInputs s = shading_inputs(material, m, t, tbn_mapped_normal(tbn, m.clearcoat_normal), in_world_scale);
  vec3 v = normalize(toward_eye(view, in_world));
  vec3 color =
      shade_ambient(view, s, n, v, t) + ambient_transmission(view, s, n, v, in_world) + m.emissive * coat_transmission(s, v);
  color = add_light_list(color, s, n, v, in_world);
  if (material_unlit(material)) color = m.base_color;  // no light: the base colour as it is
  // Blended surfaces are mapped before the blend, as the glTF Sample Viewer draws them.
  out_color = vec4(tone_map(color, view.exposure.x, view.tone_mapping.x), opacity);
}
