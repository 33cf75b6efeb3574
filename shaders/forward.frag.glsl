#version 460
#extension GL_GOOGLE_include_directive : require

// Forward pass, fragment stage: Phong lighting entirely in tangent space, with the normal taken
// from the normal map (or the procedural pattern) as it is, no frame reconstruction needed.

#include "lighting.glsl"
#include "material_sampling.glsl"
#include "shared/forward.h"

layout(std430, set = 0, binding = VERSOR_FORWARD_BINDING_MATERIALS) readonly buffer Materials {
  GpuMaterial materials[];
};
layout(std140, set = 0, binding = VERSOR_FORWARD_BINDING_FRAME) uniform FrameBlock { GpuFrame frame; };
layout(set = 0, binding = VERSOR_FORWARD_BINDING_BASE_COLOR) uniform sampler2D base_color_map;
layout(set = 0, binding = VERSOR_FORWARD_BINDING_NORMAL_MAP) uniform sampler2D normal_map;
layout(push_constant) uniform DrawBlock { GpuDrawConstants draw; };

layout(location = 0) in vec4 in_uv;
layout(location = 1) in vec3 in_view_tangent;
layout(location = 2) in vec3 in_world;
layout(location = 3) in vec3 in_light_tangent[VERSOR_FORWARD_LIGHT_SLOTS];

layout(location = 0) out vec4 out_color;  // linear; the sRGB target encodes it

void main() {
  GpuMaterial material = materials[draw.material_index];
  // The light and view vectors arrive in tangent space, so the normal-map texel is used as is.
  vec3 n = material_tangent_normal(material, in_uv, normal_map);
  if (!gl_FrontFacing) n = -n;  // double-sided materials: the back face's normal is reversed
  vec3 base = material_base_color(material, in_uv, base_color_map);
  vec3 v = normalize(in_view_tangent);
  vec3 color = base * frame.ambient.rgb;
  for (uint i = 0; i < min(frame.counts.x, uint(VERSOR_FORWARD_LIGHT_SLOTS)); ++i) {
    GpuLight light = frame.lights[i];
    vec3 radiance = light.color.rgb * light_attenuation(light, in_world);
    color += phong(base, material.shading.x, material.shading.y, n, normalize(in_light_tangent[i]), v, radiance);
  }
  out_color = vec4(color, 1.0);
}
