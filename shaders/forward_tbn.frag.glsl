#version 460
#extension GL_GOOGLE_include_directive : require

// Reference pipeline, fragment stage: the TBN matrix rebuilt from the interpolated normal and
// tangent (section 2.5.1's "more costly" construction), the normal map brought to world space,
// and the same Phong model as the quaternion path, lit in world space.

#include "lighting.glsl"
#include "material_sampling.glsl"
#include "tbn_frame.glsl"
#include "shared/forward_tbn.h"

layout(std430, set = 0, binding = VERSOR_TBN_BINDING_MATERIALS) readonly buffer Materials { GpuMaterial materials[]; };
layout(std140, set = 0, binding = VERSOR_TBN_BINDING_FRAME) uniform FrameBlock { GpuTbnFrame frame; };
layout(set = 0, binding = VERSOR_TBN_BINDING_BASE_COLOR) uniform sampler2D base_color_map;
layout(set = 0, binding = VERSOR_TBN_BINDING_NORMAL_MAP) uniform sampler2D normal_map;
layout(std140, set = 0, binding = VERSOR_TBN_BINDING_LIGHTS) uniform Lights { GpuLight lights[VERSOR_MAX_LIGHTS]; };
layout(push_constant) uniform DrawBlock { GpuDrawConstants draw; };

layout(location = 0) in vec4 in_uv;
layout(location = 1) in vec3 in_world;
layout(location = 2) in vec3 in_normal;
layout(location = 3) in vec4 in_tangent;

layout(location = 0) out vec4 out_color;

void main() {
  GpuMaterial material = materials[draw.material_index];
  vec3 n_tangent = material_tangent_normal(material, in_uv, normal_map);
  vec3 tangent;
  vec3 n = tbn_mapped_normal(in_normal, in_tangent, n_tangent, tangent);

  vec3 base = material_base_color(material, in_uv, base_color_map);
  vec3 v = normalize(frame.eye.xyz - in_world);
  vec3 color = base * frame.ambient.rgb;
  for (uint i = 0; i < frame.counts.x; ++i) {
    GpuLight light = lights[i];
    int type = int(light.position_type.w);
    vec3 l = normalize(type == VERSOR_LIGHT_DIRECTIONAL ? -light.direction_range.xyz : light.position_type.xyz - in_world);
    color += phong(base, material.shading.x, material.shading.y, n, l, v, light.color.rgb * light_attenuation(light, in_world));
  }
  out_color = vec4(color, 1.0);
}
