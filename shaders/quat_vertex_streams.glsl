// The quaternion path's vertex streams and node spatials (VERSOR_FORWARD_VERTEX_BINDINGS,
// shared/forward.h) and pull_vertex, which reads one vertex from them in either vertex format: the
// compact stream (decoded here) or float buffers (the float format, and the skinning and morph
// passes' outputs, which keep float for their per-frame positions and frames). Included by the
// vertex stages that draw meshes.
#ifndef VERSOR_QUAT_VERTEX_STREAMS_GLSL
#define VERSOR_QUAT_VERTEX_STREAMS_GLSL

#include "bindings.glsl"
#include "compact_vertex.glsl"
#include "shared/draw.h"
#include "shared/forward.h"

VERSOR_FORWARD_VERTEX_BINDINGS(VERSOR_DECLARE_BINDING)

struct QuatVertex {
  vec3 position;    // object space (world space for skinned vertices)
  float handedness;
  vec4 frame;       // tangent-frame quaternion
  vec4 uv01;        // TEXCOORD_0, TEXCOORD_1 (or _0 again)
  vec4 uv23;        // TEXCOORD_2, TEXCOORD_3 (or _0 again)
  vec4 color;       // COLOR_0, linear (white when the mesh has none)
};

// Vertex `i`, read from the streams that `float_streams` (VERSOR_FLOAT_* bits) names.
QuatVertex pull_vertex(uint i, uint float_streams) {
  QuatVertex v;
  uvec4 packed = (float_streams & (VERSOR_FLOAT_FRAMES | VERSOR_FLOAT_ATTRIBUTES)) !=
                         (VERSOR_FLOAT_FRAMES | VERSOR_FLOAT_ATTRIBUTES)
                     ? compact_vertices[i]
                     : uvec4(0u);
  if ((float_streams & VERSOR_FLOAT_FRAMES) != 0u) {
    vec4 position_handedness = positions[i];
    v.position = position_handedness.xyz;
    v.handedness = position_handedness.w;
    v.frame = frames[i];
  } else {
    v.position = decode_compact_position(packed, compact_ranges);
    v.handedness = decode_compact_handedness(packed);
    v.frame = decode_compact_quaternion(packed);
  }
  if ((float_streams & VERSOR_FLOAT_ATTRIBUTES) != 0u) {
    v.uv01 = vec4(uvs[i], uvs1[i]);
    v.uv23 = vec4(uvs2[i], uvs3[i]);
    v.color = colors[i];
  } else {
    uint sets = compact_ranges.streams.x;
    vec2 uv0 = decode_compact_uv(packed.w, compact_ranges.uv_ranges[0]);
    vec2 uv1 = (sets & VERSOR_COMPACT_HAS_UV1) != 0u ? decode_compact_uv(compact_uvs1[i], compact_ranges.uv_ranges[1]) : uv0;
    vec2 uv2 = (sets & VERSOR_COMPACT_HAS_UV2) != 0u ? decode_compact_uv(compact_uvs2[i], compact_ranges.uv_ranges[2]) : uv0;
    vec2 uv3 = (sets & VERSOR_COMPACT_HAS_UV3) != 0u ? decode_compact_uv(compact_uvs3[i], compact_ranges.uv_ranges[3]) : uv0;
    v.uv01 = vec4(uv0, uv1);
    v.uv23 = vec4(uv2, uv3);
    v.color = compact_ranges.streams.y != 0u ? colors[i] : vec4(1.0);
  }
  return v;
}

#endif
