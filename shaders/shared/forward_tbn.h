// The reference pipeline's vertex bindings (forward_tbn.*.glsl, gbuffer_tbn.frag.glsl), after the
// bindings every draw has (draw.h): the conventional way, with NORMAL and TANGENT vertex
// attributes and matrices made by GLM on the CPU. It shares nothing with the quaternion path but
// the view, light and material data, so that comparing the two pictures tests the quaternion
// path against an independent one.
#ifndef VERSOR_SHARED_FORWARD_TBN_H
#define VERSOR_SHARED_FORWARD_TBN_H

#include "draw.h"
#include "prelude.h"

#define VERSOR_TBN_BINDING_POSITIONS (VERSOR_DRAW_BINDING_VERTICES + 0)  // vec4[]: position xyz
#define VERSOR_TBN_BINDING_NORMALS (VERSOR_DRAW_BINDING_VERTICES + 1)    // vec4[]: normal xyz
#define VERSOR_TBN_BINDING_TANGENTS (VERSOR_DRAW_BINDING_VERTICES + 2)   // vec4[]: tangent, w sign
#define VERSOR_TBN_BINDING_UVS (VERSOR_DRAW_BINDING_VERTICES + 3)        // vec2[]
#define VERSOR_TBN_BINDING_UVS1 (VERSOR_DRAW_BINDING_VERTICES + 4)       // vec2[]
#define VERSOR_TBN_BINDING_NODES (VERSOR_DRAW_BINDING_VERTICES + 5)      // GpuNodeMatrices[]
#define VERSOR_TBN_BINDING_COLORS (VERSOR_DRAW_BINDING_VERTICES + 6)  // vec4[]: COLOR_0 (or white)
#define VERSOR_TBN_BINDING_UVS2 (VERSOR_DRAW_BINDING_VERTICES + 7)    // vec2[]: TEXCOORD_2 (or _0)
#define VERSOR_TBN_BINDING_UVS3 (VERSOR_DRAW_BINDING_VERTICES + 8)    // vec2[]: TEXCOORD_3 (or _0)

// The reference path's vertex buffers (declared by tbn_vertex_inputs.glsl).
#define VERSOR_TBN_VERTEX_BINDINGS(X) \
  X(VERSOR_TBN_BINDING_POSITIONS, storage_buffer, vertex, readonly, Positions, vec4 positions[]) \
  X(VERSOR_TBN_BINDING_NORMALS, storage_buffer, vertex, readonly, Normals, vec4 normals[]) \
  X(VERSOR_TBN_BINDING_TANGENTS, storage_buffer, vertex, readonly, Tangents, vec4 tangents[]) \
  VERSOR_UV_STREAM_BINDINGS(X, VERSOR_TBN_BINDING_UVS, VERSOR_TBN_BINDING_UVS1, VERSOR_TBN_BINDING_UVS2, \
                            VERSOR_TBN_BINDING_UVS3) \
  X(VERSOR_TBN_BINDING_NODES, storage_buffer, vertex, readonly, Nodes, GpuNodeMatrices nodes[]) \
  X(VERSOR_TBN_BINDING_COLORS, storage_buffer, vertex, readonly, Colors, vec4 colors[])

// The reference path's draw layout: the draw bindings and these vertex buffers (versor/gpu/binding_list.h).
#define VERSOR_TBN_BINDINGS(X) \
  VERSOR_DRAW_BINDINGS(X) \
  VERSOR_TBN_VERTEX_BINDINGS(X)

VERSOR_SHARED_BEGIN

struct GpuNodeMatrices {
  mat4 model;   // node to world
  mat4 normal;  // inverse transpose of the model matrix's 3x3 part (in a mat4 for the layout)
};
VERSOR_CHECK_LAYOUT(GpuNodeMatrices, 128);

VERSOR_SHARED_END

#endif
