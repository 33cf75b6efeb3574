#version 460
#extension GL_GOOGLE_include_directive : require

// Forward pass, fragment stage: lighting entirely in tangent space, with the normal taken from
// the normal map (or the procedural pattern) as it is, no frame reconstruction needed.

#include "draw_inputs.glsl"
#include "material_shading.glsl"
#include "quat.glsl"
#include "shadows.glsl"
#include "shared/forward.h"
#include "shared/varyings.h"
#include "tone_mapping.glsl"

VERSOR_FORWARD_VARYINGS(VERSOR_VARYING_IN)

layout(location = 0) out vec4 out_color;  // linear; the sRGB target encodes it

void main() {
  GpuMaterial material = materials[draw.material_index];
  MaterialSample m = sample_material(material, in_uv, in_uv23, in_color);
  float opacity = apply_alpha_mode(material, m.opacity);
  // The light and view vectors arrive in tangent space, so the normal-map texel is used as is.
  vec3 n = gl_FrontFacing ? m.normal : -m.normal;  // double-sided: the back face's normal reversed
  vec3 t = m.anisotropy > 0.0 ? anisotropy_tangent_space(m.anisotropy_direction, m.normal) : vec3(1.0, 0.0, 0.0);
  vec3 nc = gl_FrontFacing ? m.clearcoat_normal : -m.clearcoat_normal;
  ShadingInputs s = shading_inputs(material, m, t, nc, 1.0);  // opaque: no volume
  uint model = view.shading.x;
  vec3 v = normalize(in_view_tangent);
  // The ambient light is looked up in world space: the mapped normal (and the anisotropy
  // tangent) taken back through the frame.
  vec4 q = normalize(in_world_to_tangent);
  float h = in_handedness >= 0.0 ? 1.0 : -1.0;
  vec3 t_world = m.anisotropy > 0.0 ? qtangent_to_object(q, h, t) : t;
  vec3 n_world = qtangent_to_object(q, h, n);
  vec3 color = shade_ambient(view, with_clearcoat_normal(s, qtangent_to_object(q, h, nc)), n_world,
                             normalize(toward_eye(view, in_world)), t_world) +
               m.emissive * coat_transmission(s, v);
  float view_distance = shadow_view_distance(view, in_world);
  // The lights with shadow views first, then the others without lookups (shadowed_light_end).
  uint count = min(view.counts.x, uint(VERSOR_FORWARD_LIGHT_SLOTS));
  uint shadowed = min(shadowed_light_end(), count);
  for (uint i = 0; i < shadowed; ++i) {
    GpuLight light = view.lights[i];
    vec3 radiance = light.color.rgb * light_attenuation(light, in_world) *
                    light_shadow(light, in_world, n_world, view_distance);
    color += shade_light(model, s, n, normalize(in_light_tangent[i]), v, radiance);
  }
  for (uint i = shadowed; i < count; ++i) {
    GpuLight light = view.lights[i];
    vec3 radiance = light.color.rgb * light_attenuation(light, in_world);
    color += shade_light(model, s, n, normalize(in_light_tangent[i]), v, radiance);
  }
  if (material_unlit(material)) color = m.base_color;  // no light: the base colour as it is
  // Blended surfaces are mapped before the blend, as the glTF Sample Viewer draws them.
  out_color = vec4(tone_map(color, view.exposure.x, view.tone_mapping.x), opacity);
}
