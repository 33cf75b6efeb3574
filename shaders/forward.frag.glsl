#version 460
#extension GL_GOOGLE_include_directive : require

// Forward pass, fragment stage: Phong lighting entirely in tangent space, with the normal taken
// from the (procedural) tangent-space normal map as it is, no frame reconstruction needed.

#include "normal_pattern.glsl"
#include "shared/forward.h"

layout(std430, set = 0, binding = VERSOR_FORWARD_BINDING_MATERIALS) readonly buffer Materials {
  GpuMaterial materials[];
};
layout(std140, set = 0, binding = VERSOR_FORWARD_BINDING_FRAME) uniform FrameBlock { GpuFrame frame; };
layout(push_constant) uniform DrawBlock { GpuDrawConstants draw; };

layout(location = 0) in vec2 in_uv;
layout(location = 1) in vec3 in_light_tangent;
layout(location = 2) in vec3 in_view_tangent;

layout(location = 0) out vec4 out_color;  // linear; the sRGB target encodes it

void main() {
  GpuMaterial material = materials[draw.material_index];
  // The light and view vectors arrive in tangent space, so the normal-map texel is used as is.
  vec3 n = pattern_normal(material, in_uv);
  vec3 l = normalize(in_light_tangent);
  vec3 v = normalize(in_view_tangent);

  vec3 base = material.base_color.rgb * pattern_checker(material, in_uv);
  float diffuse = max(dot(n, l), 0.0);
  vec3 r = reflect(-l, n);
  float specular = diffuse > 0.0 ? pow(max(dot(r, v), 0.0), material.shading.y) : 0.0;
  vec3 light = frame.light.color.rgb;
  vec3 color = base * (frame.ambient.rgb + diffuse * light) + material.shading.x * specular * light;
  out_color = vec4(color, 1.0);
}
