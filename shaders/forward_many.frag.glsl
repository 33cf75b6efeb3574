#version 460
#extension GL_GOOGLE_include_directive : require

// Forward pass, many-lights variant, fragment stage (vertex stage: surface_frame.vert.glsl): the
// interpolated frame quaternion is normalized (right only after the hemisphere preprocessing, as
// in the G-buffer pass), and every light of the list is brought into tangent space here, per
// fragment; the normal-map texel is used as it is.

#include "lighting.glsl"
#include "material_sampling.glsl"
#include "quat.glsl"
#include "shared/forward.h"

layout(std430, set = 0, binding = VERSOR_FORWARD_BINDING_MATERIALS) readonly buffer Materials {
  GpuMaterial materials[];
};
layout(std140, set = 0, binding = VERSOR_FORWARD_BINDING_FRAME) uniform FrameBlock { GpuFrame frame; };
layout(std140, set = 0, binding = VERSOR_FORWARD_BINDING_LIGHTS) uniform Lights { GpuLight lights[VERSOR_MAX_LIGHTS]; };
layout(set = 0, binding = VERSOR_FORWARD_BINDING_BASE_COLOR) uniform sampler2D base_color_map;
layout(set = 0, binding = VERSOR_FORWARD_BINDING_NORMAL_MAP) uniform sampler2D normal_map;
layout(push_constant) uniform DrawBlock { GpuDrawConstants draw; };

layout(location = 0) in vec4 in_uv;
layout(location = 1) in vec4 in_world_to_tangent;
layout(location = 2) in float in_handedness;
layout(location = 3) in vec3 in_world;

layout(location = 0) out vec4 out_color;

void main() {
  GpuMaterial material = materials[draw.material_index];
  vec4 q = normalize(in_world_to_tangent);
  float h = in_handedness >= 0.0 ? 1.0 : -1.0;
  vec3 n = material_tangent_normal(material, in_uv, normal_map);
  if (!gl_FrontFacing) n = -n;
  vec3 base = material_base_color(material, in_uv, base_color_map);
  vec3 eye = frame.camera.camera_to_world.position_scale.xyz;
  vec3 v = normalize(qtangent_from_object(q, h, eye - in_world));
  vec3 color = base * frame.ambient.rgb;
  for (uint i = 0u; i < frame.counts.y; ++i) {
    GpuLight light = lights[i];
    vec3 d = light.position_type.xyz - in_world;
    float range = light.direction_range.w;
    if (range > 0.0 && dot(d, d) >= range * range) continue;  // beyond its range: no light
    vec3 to_light = int(light.position_type.w) == VERSOR_LIGHT_DIRECTIONAL ? -light.direction_range.xyz : d;
    vec3 l = normalize(qtangent_from_object(q, h, to_light));
    color += phong(base, material.shading.x, material.shading.y, n, l, v, light.color.rgb * light_attenuation(light, in_world));
  }
  out_color = vec4(color, 1.0);
}
