#version 460
#extension GL_GOOGLE_include_directive : require

// G-buffer pass, fragment stage (vertex stage: surface_frame.vert.glsl): the interpolated frame is normalized and turned by the smallest
// rotation that takes its normal onto the normal-map normal; that quaternion, the whole surface
// orientation, goes into one 32-bit target with the handedness in its top bit.

#include "gbuffer_packing.glsl"
#include "material_sampling.glsl"
#include "quat.glsl"
#include "shared/deferred.h"

layout(std430, set = 0, binding = VERSOR_FORWARD_BINDING_MATERIALS) readonly buffer Materials {
  GpuMaterial materials[];
};
layout(set = 0, binding = VERSOR_FORWARD_BINDING_BASE_COLOR) uniform sampler2D base_color_map;
layout(set = 0, binding = VERSOR_FORWARD_BINDING_NORMAL_MAP) uniform sampler2D normal_map;
layout(push_constant) uniform DrawBlock { GpuDrawConstants draw; };

layout(location = 0) in vec4 in_uv;
layout(location = 1) in vec4 in_world_to_tangent;
layout(location = 2) in float in_handedness;

layout(location = VERSOR_GBUFFER_ORIENTATION) out uint out_orientation;
layout(location = VERSOR_GBUFFER_MATERIAL) out vec4 out_material;

void main() {
  GpuMaterial material = materials[draw.material_index];
  vec4 world_to_tangent = normalize(in_world_to_tangent);
  float handedness = in_handedness >= 0.0 ? 1.0 : -1.0;
  vec3 n = material_tangent_normal(material, in_uv, normal_map);
  if (!gl_FrontFacing) n = -n;  // double-sided materials: the back face's normal is reversed
  out_orientation = pack_frame_32(qtangent_with_normal(world_to_tangent, handedness, n), handedness);
  out_material = vec4(material_base_color(material, in_uv, base_color_map),
                      material.shading.w / 255.0);
}
