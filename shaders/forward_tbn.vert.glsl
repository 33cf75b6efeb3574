#version 460
#extension GL_GOOGLE_include_directive : require

// Reference pipeline, vertex stage: NORMAL and TANGENT attributes, model and normal matrices, a
// view-projection matrix. No quaternion anywhere (quat.glsl is not included).

#include "draw_inputs.glsl"
#include "shared/forward_tbn.h"

layout(std430, set = 0, binding = VERSOR_TBN_BINDING_POSITIONS) readonly buffer Positions { vec4 positions[]; };
layout(std430, set = 0, binding = VERSOR_TBN_BINDING_NORMALS) readonly buffer Normals { vec4 normals[]; };
layout(std430, set = 0, binding = VERSOR_TBN_BINDING_TANGENTS) readonly buffer Tangents { vec4 tangents[]; };
layout(std430, set = 0, binding = VERSOR_TBN_BINDING_UVS) readonly buffer Uvs { vec2 uvs[]; };
layout(std430, set = 0, binding = VERSOR_TBN_BINDING_UVS1) readonly buffer Uvs1 { vec2 uvs1[]; };
layout(std430, set = 0, binding = VERSOR_TBN_BINDING_UVS2) readonly buffer Uvs2 { vec2 uvs2[]; };
layout(std430, set = 0, binding = VERSOR_TBN_BINDING_UVS3) readonly buffer Uvs3 { vec2 uvs3[]; };
layout(std430, set = 0, binding = VERSOR_TBN_BINDING_NODES) readonly buffer Nodes { GpuNodeMatrices nodes[]; };
layout(std430, set = 0, binding = VERSOR_TBN_BINDING_COLORS) readonly buffer Colors { vec4 colors[]; };

layout(location = 0) out vec4 out_uv;
layout(location = 1) out vec3 out_world;
layout(location = 2) out vec3 out_normal;   // world space
layout(location = 3) out vec4 out_tangent;  // world space, w = bitangent sign
layout(location = 4) out vec4 out_color;    // COLOR_0
layout(location = 5) out vec4 out_uv23;     // TEXCOORD_2, TEXCOORD_3

void main() {
  GpuNodeMatrices node = nodes[draw.node_index + gl_InstanceIndex];
  vec4 world = node.model * vec4(positions[gl_VertexIndex].xyz, 1.0);
  gl_Position = view.view_projection * world;
  out_world = world.xyz;
  out_normal = mat3(node.normal) * normals[gl_VertexIndex].xyz;
  vec4 tangent = tangents[gl_VertexIndex];
  out_tangent = vec4(mat3(node.model) * tangent.xyz, tangent.w);
  out_uv = vec4(uvs[gl_VertexIndex], uvs1[gl_VertexIndex]);
  out_color = colors[gl_VertexIndex];
  out_uv23 = vec4(uvs2[gl_VertexIndex], uvs3[gl_VertexIndex]);
}
