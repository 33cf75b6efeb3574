#version 460
#extension GL_GOOGLE_include_directive : require

#include "bindings.glsl"
#include "compact_vertex.glsl"
#include "gbuffer_packing.glsl"
#include "quat.glsl"
#include "shared/quat_parity.h"

layout(local_size_x = VERSOR_PARITY_WORKGROUP_SIZE) in;

VERSOR_PARITY_BINDINGS(VERSOR_DECLARE_BINDING)

void main() {
  uint i = gl_GlobalInvocationID.x;
  if (i >= inputs.length()) return;
  ParityInput c = inputs[i];
  ParityOutput o;
  o.qmul_ab = qmul(c.quat_a, c.quat_b);
  o.qinv_a = qinv(c.quat_a);
  o.qrot_a = vec4(qrot(c.quat_a, c.vector.xyz), 0.0);
  o.trans_for_a = vec4(trans_for(c.vector.xyz, c.spatial_a), 0.0);
  o.trans_inv_a = vec4(trans_inv(c.vector.xyz, c.spatial_a), 0.0);
  o.combine_ab = spatial_combine(c.spatial_a, c.spatial_b);
  GpuDualQuat dq_a = dq_from_spatial(c.spatial_a);
  GpuDualQuat dq_b = dq_from_spatial(c.spatial_b);
  o.dq_apply_a = vec4(dq_apply(dq_a, c.vector.xyz * c.spatial_a.position_scale.w), 0.0);
  GpuDualQuat sum;
  sum.real = vec4(0.0);
  sum.dual = vec4(0.0);
  dq_accumulate(sum, dq_a.real, dq_a, c.weights.x);
  dq_accumulate(sum, dq_a.real, dq_b, c.weights.y);
  o.dq_blend_ab = vec4(dq_apply(dq_normalize(sum), c.vector.xyz), 0.0);
  float h = c.vector.w;
  o.to_tangent = vec4(qtangent_from_object(c.quat_a, h, c.vector.xyz), 0.0);
  o.from_tangent = vec4(qtangent_to_object(c.quat_a, h, c.vector.xyz), 0.0);
  o.projected = project_view(c.vector.xyz, c.projection);
  uint bits = pack_frame_32(c.quat_a, h);
  float unpacked_handedness;
  o.packed_frame = uvec4(bits, 0u, 0u, 0u);
  o.unpacked_frame = unpack_frame_32(bits, unpacked_handedness);
  o.with_normal = qtangent_with_normal(c.quat_a, h, normalize(c.vector.xyz));
  o.compact_frame = decode_compact_frame(c.compact_frame.x, c.compact_frame.y != 0u);
  GpuCompactRanges ranges;
  ranges.position_origin = c.compact_origin;
  ranges.position_step = c.compact_step;
  ranges.uv_ranges[0] = c.compact_uv_range;
  o.compact_position = vec4(decode_compact_position(c.compact_vertex, ranges),
                            decode_compact_handedness(c.compact_vertex));
  o.compact_quaternion = decode_compact_quaternion(c.compact_vertex);
  o.compact_uv = vec4(decode_compact_uv(c.compact_vertex.w, c.compact_uv_range), 0.0, 0.0);
  outputs[i] = o;
}
