// One case of the quat.glsl parity test (tests/gpu/quat_parity_test.cpp): the compute shader
// quat_parity.comp.glsl runs every quat.glsl function on the inputs and the test compares the
// outputs with engine/math.
#ifndef VERSOR_SHARED_QUAT_PARITY_H
#define VERSOR_SHARED_QUAT_PARITY_H

#include "prelude.h"
#include "spatial.h"

#define VERSOR_PARITY_BINDING_INPUTS 0
#define VERSOR_PARITY_BINDING_OUTPUTS 1

// The binding list of descriptor set 0 (versor/gpu/binding_list.h, shaders/bindings.glsl).
#define VERSOR_PARITY_BINDINGS(X) \
  X(VERSOR_PARITY_BINDING_INPUTS, storage_buffer, compute, readonly, Inputs, ParityInput inputs[]) \
  X(VERSOR_PARITY_BINDING_OUTPUTS, storage_buffer, compute, writeonly, Outputs, ParityOutput outputs[])
#define VERSOR_PARITY_WORKGROUP_SIZE 64

VERSOR_SHARED_BEGIN

struct ParityInput {
  vec4 quat_a;  // unit
  vec4 quat_b;  // unit, either hemisphere relative to quat_a
  vec4 vector;  // xyz: a vector / point, w: handedness (+1 / -1)
  GpuSpatial spatial_a;
  GpuSpatial spatial_b;
  vec4 weights;         // x, y: blend weights of spatial_a and spatial_b
  vec4 projection;      // as GpuCamera.projection
  uvec4 compact_frame;  // x: CompactFrame.bits, y: CompactFrame.negated (encode_compact_frame)
  uvec4 compact_vertex;  // a CompactVertex (shared/compact_vertex.h)
  vec4 compact_origin;   // its GpuCompactRanges.position_origin
  vec4 compact_step;     // its GpuCompactRanges.position_step
  vec4 compact_uv_range; // its GpuCompactRanges.uv_ranges[0]
};
VERSOR_CHECK_LAYOUT(ParityInput, 224);
VERSOR_CHECK_OFFSET(ParityInput, compact_frame, 144);
VERSOR_CHECK_OFFSET(ParityInput, spatial_a, 48);
VERSOR_CHECK_OFFSET(ParityInput, weights, 112);

struct ParityOutput {
  vec4 qmul_ab;
  vec4 qinv_a;
  vec4 qrot_a;       // xyz: qrot(quat_a, vector)
  vec4 trans_for_a;  // xyz
  vec4 trans_inv_a;  // xyz
  GpuSpatial combine_ab;
  vec4 dq_apply_a;      // xyz: dual_quat(spatial_a) applied to vector * scale_a
  vec4 dq_blend_ab;     // xyz: blend of dual_quat(a), dual_quat(b) applied to vector
  vec4 to_tangent;      // xyz: vector in the tangent space (quat_a, handedness)
  vec4 from_tangent;    // xyz: vector from that tangent space back to object space
  vec4 projected;       // clip-space position of vector seen as a camera-space point
  uvec4 packed_frame;   // x: pack_frame_32(quat_a, handedness)
  vec4 unpacked_frame;  // unpack_frame_32 of x: the quaternion (handedness checked through x)
  vec4 with_normal;     // qtangent_with_normal(quat_a, handedness, normalize(vector))
  vec4 compact_frame;       // decode_compact_frame of the input's compact_frame
  vec4 compact_position;    // xyz: the compact vertex's position, w: its handedness
  vec4 compact_quaternion;  // the compact vertex's frame quaternion
  vec4 compact_uv;          // xy: its TEXCOORD_0
};
VERSOR_CHECK_LAYOUT(ParityOutput, 304);
VERSOR_CHECK_OFFSET(ParityOutput, compact_frame, 240);
VERSOR_CHECK_OFFSET(ParityOutput, packed_frame, 192);
VERSOR_CHECK_OFFSET(ParityOutput, combine_ab, 80);
VERSOR_CHECK_OFFSET(ParityOutput, projected, 176);

VERSOR_SHARED_END

#endif
