#version 460
#extension GL_GOOGLE_include_directive : require

// Reference pipeline, vertex stage: NORMAL and TANGENT attributes, model and normal matrices, a
// view-projection matrix. No quaternion anywhere (quat.glsl is not included).

#include "shared/varyings.h"
#include "tbn_vertex_inputs.glsl"


layout(location = VERSOR_VARYING_TBN_UV) out vec4 out_uv;
layout(location = VERSOR_VARYING_TBN_WORLD) out vec3 out_world;
layout(location = VERSOR_VARYING_TBN_NORMAL) out vec3 out_normal;   // world space
layout(location = VERSOR_VARYING_TBN_TANGENT) out vec4 out_tangent;  // world space, w = bitangent sign
layout(location = VERSOR_VARYING_TBN_COLOR) out vec4 out_color;    // COLOR_0
layout(location = VERSOR_VARYING_TBN_UV23) out vec4 out_uv23;     // TEXCOORD_2, TEXCOORD_3

void main() {
  GpuNodeMatrices node = tbn_node();
  vec4 world = tbn_world_position(node);
  gl_Position = view.view_projection * world;
  out_world = world.xyz;
  out_normal = mat3(node.normal) * normals[gl_VertexIndex].xyz;
  vec4 tangent = tangents[gl_VertexIndex];
  out_tangent = vec4(mat3(node.model) * tangent.xyz, tangent.w);
  out_uv = tbn_uv01();
  out_color = colors[gl_VertexIndex];
  out_uv23 = tbn_uv23();
}
