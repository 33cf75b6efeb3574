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
  // The surface normal in the frame's rotated (right-handed) basis: qtangent_to_object() undoes
  // the x negation of a left-handed frame first.
  vec3 m = n * vec3(handedness, 1.0, 1.0);
  if (m.z < 0.0) {
    // A half turn about the tangent first keeps the shortest arc below away from its singular
    // case (m opposite to +z); it leaves the frame's handedness alone.
    world_to_tangent = qmul(vec4(1.0, 0.0, 0.0, 0.0), world_to_tangent);
    m = vec3(m.x, -m.y, -m.z);
  }
  // The shortest arc from +z to m, s; the perturbed frame is conj(s) * frame, whose normal
  // qrot_inv(frame', +z) is the normal-map normal in world space.
  vec4 arc = normalize(vec4(-m.y, m.x, 0.0, 1.0 + m.z));
  out_orientation = pack_frame_32(qmul(qconj(arc), world_to_tangent), handedness);
  out_material = vec4(material_base_color(material, in_uv, base_color_map),
                      material.shading.w / 255.0);
}
