#version 460
#extension GL_GOOGLE_include_directive : require

// Linear blend skinning with matrices, for the reference pipeline: the weighted sum of the bone
// matrices moves the position, its inverse transpose the NORMAL, itself the TANGENT. No quaternion
// code. CPU twin: versor::skin_linear (engine/geometry/skinning.cpp).

// The reference pipeline's frame streams hold NORMAL (bind_frames in, out_frames out) beside
// TANGENT; the compact ones stay unread.
#define VERSOR_SKIN_BONE mat4
#include "skinning_pass.glsl"

void main() {
  uint v = gl_GlobalInvocationID.x;
  if (v >= constants.vertex_count) return;
  mat4 m = mat4(0.0);
  float total = 0.0;
  for (uint set = 0u; set < constants.influence_sets; ++set) {
    InfluenceSet s = influences(v, set);
    for (int k = 0; k < 4; ++k) {
      float w = s.weights[k];
      if (!(w > 0.0)) continue;
      m += w * bones[s.joints[k]];
      total += w;
    }
  }
  m = total > 0.0 ? m * (1.0 / total) : mat4(1.0);
  vec4 position = bind_positions[v];
  vec4 tangent = bind_tangents[v];
  out_positions[v] = vec4((m * vec4(position.xyz, 1.0)).xyz, position.w);
  out_frames[v] = vec4(normalize(transpose(inverse(mat3(m))) * bind_frames[v].xyz), 0.0);
  out_tangents[v] = vec4(normalize(mat3(m) * tangent.xyz), tangent.w);
}
