#version 460
#extension GL_GOOGLE_include_directive : require

// Shadow pass of the reference pipeline, vertex stage: the caster's linear-blend or bind-pose
// position through its model matrix and the view's world-to-clip matrix (made by GLM). No
// quaternion anywhere, so the reference pictures check the spatial path's shadows too.

#include "shared/shadow.h"
#include "shared/varyings.h"
#include "tbn_vertex_inputs.glsl"

VERSOR_SHADOW_VARYINGS(VERSOR_VARYING_OUT)

void main() {
  GpuNodeMatrices node = tbn_node();
  vec4 world = tbn_world_position(node);
  gl_Position = shadows.views[draw.shadow_view].world_to_clip * world;
  out_uv = tbn_uv01();
  out_uv23 = tbn_uv23();
  out_color = colors[gl_VertexIndex];
}
