#version 460
#extension GL_GOOGLE_include_directive : require

// Forward pass, fragment stage: Phong lighting entirely in tangent space, with the normal taken
// from the normal map (or the procedural pattern) as it is, no frame reconstruction needed.

#include "lighting.glsl"
#include "normal_pattern.glsl"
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

vec2 uv_set(float which) { return which > 0.5 ? in_uv.zw : in_uv.xy; }

void main() {
  GpuMaterial material = materials[draw.material_index];
  int flags = int(material.textures.w);
  vec3 n = pattern_normal(material, in_uv.xy);
  if ((flags & VERSOR_MATERIAL_NORMAL_TEXTURE) != 0) {
    // glTF: texel * 2 - 1, x and y scaled by normalTexture.scale, then normalized.
    vec3 texel = texture(normal_map, uv_set(material.textures.y)).xyz * 2.0 - 1.0;
    n = normalize(texel * vec3(material.textures.z, material.textures.z, 1.0));
  }
  if (!gl_FrontFacing) n = -n;  // double-sided materials: the back face's normal is reversed

  vec3 base = material.base_color.rgb * pattern_checker(material, in_uv.xy);
  if ((flags & VERSOR_MATERIAL_BASE_COLOR_TEXTURE) != 0) {
    base *= texture(base_color_map, uv_set(material.textures.x)).rgb;
  }
  vec3 v = normalize(in_view_tangent);
  vec3 color = base * frame.ambient.rgb;
  for (uint i = 0; i < min(frame.counts.x, uint(VERSOR_FORWARD_LIGHT_SLOTS)); ++i) {
    GpuLight light = frame.lights[i];
    vec3 radiance = light.color.rgb * light_attenuation(light, in_world);
    color += phong(base, material.shading.x, material.shading.y, n, normalize(in_light_tangent[i]), v, radiance);
  }
  out_color = vec4(color, 1.0);
}
