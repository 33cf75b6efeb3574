#version 460
#extension GL_GOOGLE_include_directive : require

// Dual-quaternion skinning (the chapter's section 2.6, in a compute pass instead of transform
// feedback): up to eight influences per vertex, the bones' rigid parts blended as dual quaternions
// with the antipodality fix, their uniform scales blended beside them and applied to the bind-pose
// position first. The frame quaternion turns with the blended rotation; the handedness stays.
// CPU twin: versor::skin_dual_quaternion (engine/geometry/skinning.cpp).

#include "compact_vertex.glsl"
#include "quat.glsl"

#define VERSOR_SKIN_BONE GpuSpatial
#include "skinning_pass.glsl"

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
  for (uint set = 0u; set < constants.influence_sets; ++set) {
    InfluenceSet s = influences(v, set);
    for (int k = 0; k < 4; ++k) {
      float w = s.weights[k];
      if (!(w > 0.0)) continue;
      GpuSpatial bone = bones[s.joints[k]];
      GpuDualQuat dq = bone_dual_quat(bone);
      float bone_scale = bone.position_scale.w;
      if (total == 0.0) pivot = dq.real;  // the first influence
      dq_accumulate(sum, pivot, dq, w);
      scale += w * bone_scale;
      total += w;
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
