#version 460
#extension GL_GOOGLE_include_directive : require

// Linear blend skinning with matrices, for the reference pipeline: the weighted sum of the bone
// matrices moves the position, its inverse transpose the NORMAL, itself the TANGENT. No quaternion
// code. CPU twin: versor::skin_linear (engine/geometry/skinning.cpp).

#include "shared/skinning.h"

layout(local_size_x = VERSOR_SKIN_WORKGROUP_SIZE) in;

layout(std430, set = 0, binding = VERSOR_SKIN_BINDING_BIND_POSITIONS) readonly buffer BindPositions { vec4 bind_positions[]; };
layout(std430, set = 0, binding = VERSOR_SKIN_BINDING_BIND_FRAMES) readonly buffer BindNormals { vec4 bind_normals[]; };
layout(std430, set = 0, binding = VERSOR_SKIN_BINDING_BIND_TANGENTS) readonly buffer BindTangents { vec4 bind_tangents[]; };
layout(std430, set = 0, binding = VERSOR_SKIN_BINDING_JOINTS) readonly buffer Joints { uvec4 joints[]; };
layout(std430, set = 0, binding = VERSOR_SKIN_BINDING_WEIGHTS) readonly buffer Weights { vec4 weights[]; };
layout(std430, set = 0, binding = VERSOR_SKIN_BINDING_BONES) readonly buffer Bones { mat4 bones[]; };
layout(std430, set = 0, binding = VERSOR_SKIN_BINDING_OUT_POSITIONS) writeonly buffer OutPositions { vec4 out_positions[]; };
layout(std430, set = 0, binding = VERSOR_SKIN_BINDING_OUT_FRAMES) writeonly buffer OutNormals { vec4 out_normals[]; };
layout(std430, set = 0, binding = VERSOR_SKIN_BINDING_OUT_TANGENTS) writeonly buffer OutTangents { vec4 out_tangents[]; };
layout(push_constant) uniform Constants { GpuSkinConstants constants; };

void main() {
  uint v = gl_GlobalInvocationID.x;
  if (v >= constants.vertex_count) return;
  mat4 m = mat4(0.0);
  float total = 0.0;
  for (uint set = 0u; set < constants.influence_sets; ++set) {
    uvec4 j = joints[2u * v + set];
    vec4 w = weights[2u * v + set];
    for (int k = 0; k < 4; ++k) {
      if (!(w[k] > 0.0)) continue;
      m += w[k] * bones[j[k]];
      total += w[k];
    }
  }
  m = total > 0.0 ? m * (1.0 / total) : mat4(1.0);
  vec4 position = bind_positions[v];
  vec4 tangent = bind_tangents[v];
  out_positions[v] = vec4((m * vec4(position.xyz, 1.0)).xyz, position.w);
  out_normals[v] = vec4(normalize(transpose(inverse(mat3(m))) * bind_normals[v].xyz), 0.0);
  out_tangents[v] = vec4(normalize(mat3(m) * tangent.xyz), tangent.w);
}
