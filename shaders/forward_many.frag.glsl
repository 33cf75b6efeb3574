#version 460
#extension GL_GOOGLE_include_directive : require

// Forward pass, many-lights variant, fragment stage (vertex stage: surface_frame.vert.glsl): the
// interpolated frame quaternion is normalized (right only after the hemisphere preprocessing, as
// in the G-buffer pass) and brings the normal-map texel into world space, once per fragment;
// every light of the list is shaded there, as the deferred lighting does. (Bringing each light
// into tangent space instead cost a rotation per light per fragment: 8% of a 16-light frame.)

#include "draw_inputs.glsl"
#include "light_list.glsl"
#include "material_shading.glsl"
#include "transmission.glsl"
#include "quat.glsl"
#include "shared/varyings.h"
#include "tone_mapping.glsl"

VERSOR_FRAME_VARYINGS(VERSOR_VARYING_IN)
layout(location = 0) out vec4 out_color;

void main() {
  GpuMaterial material = materials[draw.material_index];
  MaterialSample m = sample_material(material, in_uv, in_uv23, in_color);
  float opacity = apply_alpha_mode(material, m.opacity);
  vec4 q = normalize(in_world_to_tangent);
  float h = in_handedness >= 0.0 ? 1.0 : -1.0;
  vec3 n = gl_FrontFacing ? m.normal : -m.normal;
  vec3 t = m.anisotropy > 0.0 ? anisotropy_tangent_space(m.anisotropy_direction, m.normal) : vec3(1.0, 0.0, 0.0);
  vec3 t_world = m.anisotropy > 0.0 ? qtangent_to_object(q, h, t) : t;
  vec3 n_world = qtangent_to_object(q, h, n);
  vec3 nc_world = qtangent_to_object(q, h, gl_FrontFacing ? m.clearcoat_normal : -m.clearcoat_normal);
  ShadingInputs s = shading_inputs(material, m, t_world, nc_world, in_world_scale);
  vec3 v_world = normalize(toward_eye(view, in_world));
  vec3 color = shade_ambient(view, s, n_world, v_world, t_world) + ambient_transmission(view, s, n_world, v_world, in_world) +
               m.emissive * coat_transmission(s, v_world);
  color = add_light_list(color, s, n_world, v_world, in_world);
  if (material_unlit(material)) color = m.base_color;  // no light: the base colour as it is
  // Blended surfaces are mapped before the blend, as the glTF Sample Viewer draws them.
  out_color = vec4(tone_map(color, view.exposure.x, view.tone_mapping.x), opacity);
}
