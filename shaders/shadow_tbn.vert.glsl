#version 460
#extension GL_GOOGLE_include_directive : require

// Shadow pass of the reference pipeline, vertex stage: the caster's linear-blend or bind-pose
// position through its model matrix and the view's world-to-clip matrix (made by GLM). No
// quaternion anywhere, so the reference pictures check the spatial path's shadows too.

#include "draw_inputs.glsl"
#include "shared/forward_tbn.h"
#include "shared/shadow.h"

layout(std430, set = 0, binding = VERSOR_TBN_BINDING_POSITIONS) readonly buffer Positions { vec4 positions[]; };
layout(std430, set = 0, binding = VERSOR_TBN_BINDING_UVS) readonly buffer Uvs { vec2 uvs[]; };
layout(std430, set = 0, binding = VERSOR_TBN_BINDING_UVS1) readonly buffer Uvs1 { vec2 uvs1[]; };
layout(std430, set = 0, binding = VERSOR_TBN_BINDING_UVS2) readonly buffer Uvs2 { vec2 uvs2[]; };
layout(std430, set = 0, binding = VERSOR_TBN_BINDING_UVS3) readonly buffer Uvs3 { vec2 uvs3[]; };
layout(std430, set = 0, binding = VERSOR_TBN_BINDING_NODES) readonly buffer Nodes { GpuNodeMatrices nodes[]; };
layout(std430, set = 0, binding = VERSOR_TBN_BINDING_COLORS) readonly buffer Colors { vec4 colors[]; };
layout(std430, set = 0, binding = VERSOR_SHADOW_BINDING_VIEWS) readonly buffer ShadowBlock { GpuShadowViews shadows; };

layout(location = 0) out vec4 out_uv;
layout(location = 1) out vec4 out_uv23;
layout(location = 2) out vec4 out_color;

void main() {
  GpuNodeMatrices node = nodes[draw.node_index + gl_InstanceIndex];
  vec4 world = node.model * vec4(positions[gl_VertexIndex].xyz, 1.0);
  gl_Position = shadows.views[draw.shadow_view].world_to_clip * world;
  out_uv = vec4(uvs[gl_VertexIndex], uvs1[gl_VertexIndex]);
  out_uv23 = vec4(uvs2[gl_VertexIndex], uvs3[gl_VertexIndex]);
  out_color = colors[gl_VertexIndex];
}
