#version 460
#extension GL_GOOGLE_include_directive : require

// Shadow pass, vertex stage: a caster's vertex into the light's view as KRI put it,
// trans_inv(trans_for(v, node), light view), then the view's four projection numbers. The
// vertex streams are the draws' own (compact, float, or the skinning and morph passes' outputs),
// so every caster casts from its current pose.

#include "quat.glsl"
#include "quat_vertex_inputs.glsl"
#include "shared/shadow.h"
#include "shared/varyings.h"

VERSOR_SHADOW_VARYINGS(VERSOR_VARYING_OUT)

void main() {
  QuatVertex vertex = pull_vertex(gl_VertexIndex, draw.float_streams);
  GpuSpatial node = nodes[draw.node_index + gl_InstanceIndex];
  GpuShadowView s = shadows.views[draw.shadow_view];
  gl_Position = project_view(trans_inv(trans_for(vertex.position, node), s.light_to_world), s.projection);
  out_uv = vertex.uv01;
  out_uv23 = vertex.uv23;
  out_color = vertex.color;
}
