// The compact vertex stream of the quaternion pipeline (engine/geometry/compact_vertices.cpp
// writes it; the vertex and compute passes decode it). One vertex with one UV set is 16 bytes,
// read as a uvec4:
//   x  bits 0-15 position x, bits 16-31 position y      (unorm16 within the mesh's bounds)
//   y  bits 0-15 position z, bits 16-31 the flags below
//   z  the tangent frame: CompactFrame.bits (shared/compact_frame.h)
//   w  bits 0-15 TEXCOORD_0 u, bits 16-31 v              (unorm16 within the set's range)
// Each further UV set is one more uint per vertex (u, v as above) in a stream of its own.
// A coordinate decodes as origin + code * step, with the mesh's GpuCompactRanges.
#ifndef VERSOR_SHARED_COMPACT_VERTEX_H
#define VERSOR_SHARED_COMPACT_VERTEX_H

#include "prelude.h"

#define VERSOR_COMPACT_VERTEX_BYTES 16
#define VERSOR_COMPACT_UV_BYTES 4
// Flags (the position's fourth 16 bits).
#define VERSOR_COMPACT_FLAG_MIRRORED 1u  // handedness -1
#define VERSOR_COMPACT_FLAG_NEGATED 2u   // the frame quaternion is minus the one the bits decode to

VERSOR_SHARED_BEGIN

// GpuCompactRanges.streams.x bits: which further UV sets the mesh has (its own uint stream
// each); a set it lacks reads as TEXCOORD_0, as glTF texture references to it do elsewhere.
#define VERSOR_COMPACT_HAS_UV1 1u
#define VERSOR_COMPACT_HAS_UV2 2u
#define VERSOR_COMPACT_HAS_UV3 4u
// GpuCompactRanges.streams.y: 1 when the mesh has COLOR_0 (a float stream), else it is white.

// The stream and its ranges in a pass's binding list (versor/gpu/binding_list.h,
// shaders/bindings.glsl), at the bindings `vertices` and `ranges`, read by `stages`.
#define VERSOR_COMPACT_VERTEX_BINDINGS(X, vertices, ranges, stages) \
  X(vertices, storage_buffer, stages, readonly, Compact, uvec4 compact_vertices[]) \
  X(ranges, storage_buffer, stages, readonly, CompactRanges, GpuCompactRanges compact_ranges)

// How a mesh's codes map back to coordinates: value = origin + code * step, per component.
struct GpuCompactRanges {
  vec4 position_origin;  // xyz; w unused
  vec4 position_step;    // xyz; w unused
  vec4 uv_ranges[4];     // TEXCOORD_n: xy origin, zw step
  uvec4 streams;         // x: VERSOR_COMPACT_HAS_UV* bits, y: has COLOR_0; zw unused
};
VERSOR_CHECK_LAYOUT(GpuCompactRanges, 112);
VERSOR_CHECK_OFFSET(GpuCompactRanges, streams, 96);
VERSOR_CHECK_OFFSET(GpuCompactRanges, uv_ranges, 32);

VERSOR_SHARED_END

#endif
