#version 460
#extension GL_GOOGLE_include_directive : require

// Dual-quaternion skinning (the chapter's section 2.6, in a compute pass instead of transform
// feedback): up to eight influences per vertex, the bones' rigid parts blended as dual quaternions
// with the antipodality fix, their uniform scales blended beside them and applied to the bind-pose
// position first. The frame quaternion turns with the blended rotation; the handedness stays.
// CPU twin: versor::skin_dual_quaternion (engine/geometry/skinning.cpp).

#include "compact_vertex.glsl"
#include "quat.glsl"
#include "shared/skinning.h"

layout(local_size_x = VERSOR_SKIN_WORKGROUP_SIZE) in;

layout(std430, set = 0, binding = VERSOR_SKIN_BINDING_BIND_POSITIONS) readonly buffer BindPositions { vec4 bind_positions[]; };
layout(std430, set = 0, binding = VERSOR_SKIN_BINDING_BIND_FRAMES) readonly buffer BindFrames { vec4 bind_frames[]; };
layout(std430, set = 0, binding = VERSOR_SKIN_BINDING_JOINTS) readonly buffer Joints { uvec4 joints[]; };
layout(std430, set = 0, binding = VERSOR_SKIN_BINDING_WEIGHTS) readonly buffer Weights { vec4 weights[]; };
layout(std430, set = 0, binding = VERSOR_SKIN_BINDING_BONES) readonly buffer Bones { GpuSpatial bones[]; };
layout(std430, set = 0, binding = VERSOR_SKIN_BINDING_OUT_POSITIONS) writeonly buffer OutPositions { vec4 out_positions[]; };
layout(std430, set = 0, binding = VERSOR_SKIN_BINDING_OUT_FRAMES) writeonly buffer OutFrames { vec4 out_frames[]; };
layout(std430, set = 0, binding = VERSOR_SKIN_BINDING_COMPACT) readonly buffer Compact { uvec4 compact_vertices[]; };
layout(std430, set = 0, binding = VERSOR_SKIN_BINDING_COMPACT_RANGES) readonly buffer CompactRanges { GpuCompactRanges compact_ranges; };
layout(std430, set = 0, binding = VERSOR_SKIN_BINDING_COMPACT_JOINTS) readonly buffer CompactJoints { uint compact_joints[]; };
layout(std430, set = 0, binding = VERSOR_SKIN_BINDING_COMPACT_WEIGHTS) readonly buffer CompactWeights { uint compact_weights[]; };
layout(push_constant) uniform Constants { GpuSkinConstants constants; };

// Influence set `set` of vertex v, from whichever form the mesh has.
void influences(uint v, uint set, out uvec4 j, out vec4 w) {
  if ((constants.compact_inputs & VERSOR_SKIN_COMPACT_INFLUENCES) == 0u) {
    j = joints[2u * v + set];
    w = weights[2u * v + set];
    return;
  }
  uint at = v * constants.influence_sets + set;
  w = unpackUnorm4x8(compact_weights[at]);
  if ((constants.compact_inputs & VERSOR_SKIN_WIDE_JOINTS) != 0u) {
    uint lo = compact_joints[2u * at], hi = compact_joints[2u * at + 1u];
    j = uvec4(lo & 0xffffu, lo >> 16, hi & 0xffffu, hi >> 16);
  } else {
    uint packed = compact_joints[at];
    j = uvec4(packed & 0xffu, (packed >> 8) & 0xffu, (packed >> 16) & 0xffu, packed >> 24);
  }
}

// A bone as a dual quaternion. A bone moves from the bind pose, so its rotation is taken on the
// identity's side (w >= 0): then neighbouring vertices blend to quaternions of one sign and their
// skinned frames stay in one 4D hemisphere, as the G-buffer's interpolation needs.
GpuDualQuat bone_dual_quat(GpuSpatial bone) {
  GpuDualQuat dq = dq_from_spatial(bone);
  if (dq.real.w < 0.0) {
    dq.real = -dq.real;
    dq.dual = -dq.dual;
  }
  return dq;
}

void main() {
  uint v = gl_GlobalInvocationID.x;
  if (v >= constants.vertex_count) return;
  vec4 position, frame;
  if ((constants.compact_inputs & VERSOR_SKIN_COMPACT_VERTICES) != 0u) {
    position = decode_compact_position_handedness(compact_vertices[v], compact_ranges);
    frame = decode_compact_quaternion(compact_vertices[v]);
  } else {
    position = bind_positions[v];
    frame = bind_frames[v];
  }
  GpuDualQuat sum;
  sum.real = vec4(0.0);
  sum.dual = vec4(0.0);
  vec4 pivot = vec4(0.0);
  float scale = 0.0, total = 0.0;
  bool first = true;
  for (uint set = 0u; set < constants.influence_sets; ++set) {
    uvec4 j;
    vec4 w;
    influences(v, set, j, w);
    for (int k = 0; k < 4; ++k) {
      if (!(w[k] > 0.0)) continue;
      GpuSpatial bone = bones[j[k]];
      GpuDualQuat dq = bone_dual_quat(bone);
      float bone_scale = bone.position_scale.w;
      if (first) pivot = dq.real;
      first = false;
      dq_accumulate(sum, pivot, dq, w[k]);
      scale += w[k] * bone_scale;
      total += w[k];
    }
  }
  if (!(total > 0.0)) {  // no influence: the bind pose
    out_positions[v] = position;
    out_frames[v] = frame;
    return;
  }
  GpuDualQuat blended = dq_normalize(sum);
  out_positions[v] = vec4(dq_apply(blended, position.xyz * (scale / total)), position.w);
  out_frames[v] = normalize(qmul(frame, qconj(blended.real)));
}
