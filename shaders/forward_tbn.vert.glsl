#version 460
#extension GL_GOOGLE_include_directive : require

// Reference pipeline, vertex stage: NORMAL and TANGENT attributes, model and normal matrices, a
// view-projection matrix. No quaternion anywhere (quat.glsl is not included).

#include "shared/varyings.h"
#include "tbn_vertex_inputs.glsl"


VERSOR_TBN_VARYINGS(VERSOR_VARYING_OUT)

void main() {
  GpuNodeMatrices node = tbn_node();
  vec4 world = tbn_world_position(node);
  gl_Position = view.view_projection * world;
  out_world = world.xyz;
  out_world_scale = length(node.model[0].xyz);
  out_normal = mat3(node.normal) * normals[gl_VertexIndex].xyz;
  vec4 tangent = tangents[gl_VertexIndex];
  out_tangent = vec4(mat3(node.model) * tangent.xyz, tangent.w);
  out_uv = tbn_uv01();
  out_color = colors[gl_VertexIndex];
  out_uv23 = tbn_uv23();
}
