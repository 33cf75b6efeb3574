#version 460
#extension GL_GOOGLE_include_directive : require

// Surface bake, vertex stage: the mesh is drawn at its TEXCOORD_0 (the UV rectangle uv_rect covers
// the target, its smaller v at the top row as for texture sampling), carrying its world-space position,
// handedness and world-to-tangent quaternion to be interpolated (the chapter's "baking the
// surface basis into UV textures").

#include "quat.glsl"
#include "quat_vertex_streams.glsl"
#include "shared/surface_bake.h"
#include "shared/varyings.h"

layout(push_constant) uniform BakeBlock { GpuBakeConstants bake; };

VERSOR_BAKE_VARYINGS(VERSOR_VARYING_OUT)

void main() {
  QuatVertex vertex = pull_vertex(gl_VertexIndex, bake.draw.float_streams);
  GpuSpatial node = nodes[bake.draw.node_index];
  out_world = trans_for(vertex.position, node);
  out_world_to_tangent = qtangent_world(vertex.frame, node.rotation);
  out_handedness = vertex.handedness;
  vec2 uv = (vertex.uv01.xy - bake.uv_rect.xy) / (bake.uv_rect.zw - bake.uv_rect.xy);
  gl_Position = vec4(uv * 2.0 - 1.0, 0.5, 1.0);
}
