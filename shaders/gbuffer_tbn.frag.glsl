#version 460
#extension GL_GOOGLE_include_directive : require

// Reference G-buffer pass, fragment stage (vertex stage: forward_tbn.vert.glsl): the conventional
// TBN frame with the normal map applied, stored as a world normal and a world tangent with the
// handedness, each in a 32-bit 10:10:10:2 target; for an anisotropic material the tangent stored
// is the anisotropy direction. No quaternion code.

#include "draw_inputs.glsl"
#include "gbuffer_outputs.glsl"
#include "material_shading.glsl"
#include "shared/varyings.h"
#include "tbn_frame.glsl"

VERSOR_TBN_VARYINGS(VERSOR_VARYING_IN)
layout(location = VERSOR_GBUFFER_TBN_NORMAL) out vec4 out_normal;
layout(location = VERSOR_GBUFFER_TBN_TANGENT) out vec4 out_tangent;

void main() {
  GpuMaterial material = materials[draw.material_index];
  MaterialSample m = sample_material(material, in_uv, in_uv23, in_color);
  apply_alpha_mode(material, m.opacity);
  mat3 tbn = tbn_matrix(in_normal, in_tangent);
  vec3 n = tbn_mapped_normal(tbn, m.normal);
  vec3 t;
  if (m.anisotropy > 0.0) {
    t = normalize(tbn * anisotropy_tangent_space(m.anisotropy_direction, m.normal));
  } else {
    t = tbn[0] - n * dot(n, tbn[0]);  // the tangent kept perpendicular to the mapped normal
    t = dot(t, t) > 1e-12 ? normalize(t) : tbn[0];
  }
  out_normal = vec4(n * 0.5 + 0.5, 0.0);
  out_tangent = vec4(t * 0.5 + 0.5, in_tangent.w > 0.0 ? 1.0 : 0.0);
  // The clearcoat normal in the stored frame (t, n x t, n), as the lighting rebuilds it.
  vec3 nc = tbn_mapped_normal(tbn, m.clearcoat_normal);
  write_material_targets(material, m, vec3(dot(nc, t), dot(nc, cross(n, t)), dot(nc, n)));
}
