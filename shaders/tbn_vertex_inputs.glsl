// The vertex inputs of the reference pipeline's draws (shared/forward_tbn.h bindings): float
// streams indexed by gl_VertexIndex and node matrices, with every draw's inputs
// (draw_inputs.glsl). Included by forward_tbn.vert.glsl and shadow_tbn.vert.glsl.
#ifndef VERSOR_TBN_VERTEX_INPUTS_GLSL
#define VERSOR_TBN_VERTEX_INPUTS_GLSL

#include "draw_inputs.glsl"
#include "shared/forward_tbn.h"

VERSOR_TBN_VERTEX_BINDINGS(VERSOR_DECLARE_BINDING)

// The draw's node for this instance, and the vertex's world position through its model matrix.
GpuNodeMatrices tbn_node() { return nodes[draw.node_index + gl_InstanceIndex]; }
vec4 tbn_world_position(GpuNodeMatrices node) {
  return node.model * vec4(positions[gl_VertexIndex].xyz, 1.0);
}
// TEXCOORD_0 and _1, and TEXCOORD_2 and _3, as the fragment stages read them.
vec4 tbn_uv01() { return vec4(uvs[gl_VertexIndex], uvs1[gl_VertexIndex]); }
vec4 tbn_uv23() { return vec4(uvs2[gl_VertexIndex], uvs3[gl_VertexIndex]); }

#endif
