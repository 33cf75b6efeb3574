// Bindings and constants of the compute skinning passes (skinning_dq.comp.glsl for the quaternion
// pipeline, skinning_lbs.comp.glsl for the reference one) and their host code
// (engine/render/passes/skinning_pass.cpp, gpu_scene.cpp). One dispatch per skinned instance; the outputs
// replace the bind-pose vertex buffers in that instance's draws.
#ifndef VERSOR_SHARED_SKINNING_H
#define VERSOR_SHARED_SKINNING_H

#include "compact_vertex.h"
#include "prelude.h"

#define VERSOR_SKIN_WORKGROUP_SIZE 64

#define VERSOR_SKIN_BINDING_BIND_POSITIONS 0  // vec4[]: bind-pose position, w handedness
#define VERSOR_SKIN_BINDING_BIND_FRAMES 1     // vec4[]: bind-pose quaternion (DQ) / NORMAL (LBS)
#define VERSOR_SKIN_BINDING_BIND_TANGENTS 2   // vec4[]: bind-pose TANGENT (LBS only)
#define VERSOR_SKIN_BINDING_JOINTS 3   // uvec4[2 per vertex]: JOINTS_0, JOINTS_1 (0 when absent)
#define VERSOR_SKIN_BINDING_WEIGHTS 4  // vec4[2 per vertex]: WEIGHTS_0, WEIGHTS_1 (0 when absent)
#define VERSOR_SKIN_BINDING_BONES \
  5  // GpuSpatial[] (DQ) / mat4[] (LBS): bind-pose world to posed world
#define VERSOR_SKIN_BINDING_OUT_POSITIONS 6  // vec4[]: skinned world position, w handedness
#define VERSOR_SKIN_BINDING_OUT_FRAMES 7  // vec4[]: world-to-tangent quaternion (DQ) / NORMAL (LBS)
#define VERSOR_SKIN_BINDING_OUT_TANGENTS 8  // vec4[]: TANGENT, w handedness (LBS only)
// The dual-quaternion pass's compact inputs (shared/compact_vertex.h), used as
// GpuSkinConstants.compact_inputs says: the bind pose from the compact stream, the influences as
// 8-bit joints (16-bit where the skin needs them) and unorm8 weights summing to 255.
#define VERSOR_SKIN_BINDING_COMPACT 9          // uvec4[]: compact vertices
#define VERSOR_SKIN_BINDING_COMPACT_RANGES 10  // GpuCompactRanges (storage)
#define VERSOR_SKIN_BINDING_COMPACT_JOINTS \
  11  // uint[sets per vertex]: 4 x 8 bits (wide: uint[2 x sets], 4 x 16 bits)
#define VERSOR_SKIN_BINDING_COMPACT_WEIGHTS 12  // uint[sets per vertex]: 4 x unorm8

// Both skinning passes' binding list (versor/gpu/binding_list.h, shaders/bindings.glsl). The frame
// streams hold the frame quaternion (DQ) or the NORMAL (LBS); a bone is the VERSOR_SKIN_BONE that
// the shader defines before it declares the list: GpuSpatial (DQ) or mat4 (LBS).
#define VERSOR_SKIN_BINDINGS(X) \
  X(VERSOR_SKIN_BINDING_BIND_POSITIONS, storage_buffer, compute, readonly, BindPositions, vec4 bind_positions[]) \
  X(VERSOR_SKIN_BINDING_BIND_FRAMES, storage_buffer, compute, readonly, BindFrames, vec4 bind_frames[]) \
  X(VERSOR_SKIN_BINDING_BIND_TANGENTS, storage_buffer, compute, readonly, BindTangents, vec4 bind_tangents[]) \
  X(VERSOR_SKIN_BINDING_JOINTS, storage_buffer, compute, readonly, Joints, uvec4 joints[]) \
  X(VERSOR_SKIN_BINDING_WEIGHTS, storage_buffer, compute, readonly, Weights, vec4 weights[]) \
  X(VERSOR_SKIN_BINDING_BONES, storage_buffer, compute, readonly, Bones, VERSOR_SKIN_BONE bones[]) \
  X(VERSOR_SKIN_BINDING_OUT_POSITIONS, storage_buffer, compute, writeonly, OutPositions, vec4 out_positions[]) \
  X(VERSOR_SKIN_BINDING_OUT_FRAMES, storage_buffer, compute, writeonly, OutFrames, vec4 out_frames[]) \
  X(VERSOR_SKIN_BINDING_OUT_TANGENTS, storage_buffer, compute, writeonly, OutTangents, vec4 out_tangents[]) \
  VERSOR_COMPACT_VERTEX_BINDINGS(X, VERSOR_SKIN_BINDING_COMPACT, VERSOR_SKIN_BINDING_COMPACT_RANGES, compute) \
  X(VERSOR_SKIN_BINDING_COMPACT_JOINTS, storage_buffer, compute, readonly, CompactJoints, uint compact_joints[]) \
  X(VERSOR_SKIN_BINDING_COMPACT_WEIGHTS, storage_buffer, compute, readonly, CompactWeights, uint compact_weights[])

// GpuSkinConstants.compact_inputs bits.
#define VERSOR_SKIN_COMPACT_VERTICES 1u    // bind pose from the compact stream
#define VERSOR_SKIN_COMPACT_INFLUENCES 2u  // joints and weights compact
#define VERSOR_SKIN_WIDE_JOINTS 4u         // the compact joints are 16-bit

VERSOR_SHARED_BEGIN

struct GpuSkinConstants {
  uint vertex_count;
  uint influence_sets;  // 1 (JOINTS_0 only) or 2 (JOINTS_1 too): the second uvec4/vec4 is read only
                        // then
  uint compact_inputs;  // VERSOR_SKIN_COMPACT_* bits (dual-quaternion pass)
  uint reserved1;
};
VERSOR_CHECK_LAYOUT(GpuSkinConstants, 16);

VERSOR_SHARED_END

#endif
