// The quaternion path's vertex bindings (forward.*.glsl, surface_frame.vert.glsl and the G-buffer
// pass), after the bindings every draw has (draw.h): vertices pulled from storage buffers, node
// spatials.
#ifndef VERSOR_SHARED_FORWARD_H
#define VERSOR_SHARED_FORWARD_H

#include "compact_vertex.h"
#include "draw.h"
#include "prelude.h"
#include "spatial.h"

#define VERSOR_FORWARD_BINDING_POSITIONS \
  (VERSOR_DRAW_BINDING_VERTICES + 0)  // vec4[]: xyz, handedness w
#define VERSOR_FORWARD_BINDING_FRAMES \
  (VERSOR_DRAW_BINDING_VERTICES + 1)                                   // vec4[]: frame quaternion
#define VERSOR_FORWARD_BINDING_UVS (VERSOR_DRAW_BINDING_VERTICES + 2)  // vec2[]: TEXCOORD_0
#define VERSOR_FORWARD_BINDING_UVS1 \
  (VERSOR_DRAW_BINDING_VERTICES + 3)  // vec2[]: TEXCOORD_1 (or _0)
#define VERSOR_FORWARD_BINDING_NODES \
  (VERSOR_DRAW_BINDING_VERTICES + 4)  // GpuSpatial[]: node to world
#define VERSOR_FORWARD_BINDING_COLORS \
  (VERSOR_DRAW_BINDING_VERTICES + 5)  // vec4[]: COLOR_0 (or white)
#define VERSOR_FORWARD_BINDING_UVS2 \
  (VERSOR_DRAW_BINDING_VERTICES + 6)  // vec2[]: TEXCOORD_2 (or _0)
#define VERSOR_FORWARD_BINDING_UVS3 \
  (VERSOR_DRAW_BINDING_VERTICES + 7)  // vec2[]: TEXCOORD_3 (or _0)
// The compact vertex format (shared/compact_vertex.h); the float bindings above then hold only
// what the format does not (COLOR_0), or stand in as any valid buffer.
#define VERSOR_FORWARD_BINDING_COMPACT (VERSOR_DRAW_BINDING_VERTICES + 8)  // uvec4[]
#define VERSOR_FORWARD_BINDING_COMPACT_RANGES \
  (VERSOR_DRAW_BINDING_VERTICES + 9)  // GpuCompactRanges (storage)
#define VERSOR_FORWARD_BINDING_COMPACT_UVS1 \
  (VERSOR_DRAW_BINDING_VERTICES + 10)  // uint[]: TEXCOORD_1 where the mesh has it
#define VERSOR_FORWARD_BINDING_COMPACT_UVS2 (VERSOR_DRAW_BINDING_VERTICES + 11)  // uint[]
#define VERSOR_FORWARD_BINDING_COMPACT_UVS3 (VERSOR_DRAW_BINDING_VERTICES + 12)  // uint[]

// The quaternion path's vertex buffers (declared by quat_vertex_streams.glsl).
#define VERSOR_FORWARD_VERTEX_BINDINGS(X) \
  X(VERSOR_FORWARD_BINDING_POSITIONS, storage_buffer, vertex, readonly, Positions, vec4 positions[]) \
  X(VERSOR_FORWARD_BINDING_FRAMES, storage_buffer, vertex, readonly, Frames, vec4 frames[]) \
  X(VERSOR_FORWARD_BINDING_NODES, storage_buffer, vertex, readonly, Nodes, GpuSpatial nodes[]) \
  X(VERSOR_FORWARD_BINDING_COLORS, storage_buffer, vertex, readonly, Colors, vec4 colors[]) \
  VERSOR_COMPACT_VERTEX_BINDINGS(X, VERSOR_FORWARD_BINDING_COMPACT, VERSOR_FORWARD_BINDING_COMPACT_RANGES, vertex) \
  VERSOR_UV_STREAM_BINDINGS(X, VERSOR_FORWARD_BINDING_UVS, VERSOR_FORWARD_BINDING_UVS1, \
                            VERSOR_FORWARD_BINDING_UVS2, VERSOR_FORWARD_BINDING_UVS3) \
  X(VERSOR_FORWARD_BINDING_COMPACT_UVS1, storage_buffer, vertex, readonly, CompactUvs1, uint compact_uvs1[]) \
  X(VERSOR_FORWARD_BINDING_COMPACT_UVS2, storage_buffer, vertex, readonly, CompactUvs2, uint compact_uvs2[]) \
  X(VERSOR_FORWARD_BINDING_COMPACT_UVS3, storage_buffer, vertex, readonly, CompactUvs3, uint compact_uvs3[])

// The quaternion path's draw layout: the draw bindings and these vertex buffers (versor/gpu/binding_list.h).
#define VERSOR_FORWARD_BINDINGS(X) \
  VERSOR_DRAW_BINDINGS(X) \
  VERSOR_FORWARD_VERTEX_BINDINGS(X)

// Tangent-space light vectors forward.*.glsl interpolates: the one light of a one-light scene
// (scenes with more take forward_many.frag, which shades the light list in world space).
#define VERSOR_FORWARD_LIGHT_SLOTS 1

#endif
