// Decoding the compact vertex stream (shared/compact_vertex.h): the same arithmetic as
// decode_compact_vertices in engine/geometry/compact_vertices.cpp, marked precise so that the
// compiler does not fuse it into something the CPU decoder does not compute.
#ifndef VERSOR_COMPACT_VERTEX_GLSL
#define VERSOR_COMPACT_VERTEX_GLSL

#include "compact_frame.glsl"
#include "shared/compact_vertex.h"

vec3 decode_compact_position(uvec4 v, GpuCompactRanges ranges) {
  uvec3 codes = uvec3(v.x & 0xffffu, v.x >> 16, v.y & 0xffffu);
  precise vec3 position = ranges.position_origin.xyz + vec3(codes) * ranges.position_step.xyz;
  return position;
}

float decode_compact_handedness(uvec4 v) {
  return ((v.y >> 16) & VERSOR_COMPACT_FLAG_MIRRORED) != 0u ? -1.0 : 1.0;
}

// Position and handedness as the float streams hold them (xyz, w = handedness).
vec4 decode_compact_position_handedness(uvec4 v, GpuCompactRanges ranges) {
  return vec4(decode_compact_position(v, ranges), decode_compact_handedness(v));
}

// The frame quaternion, with the sign Algorithm 2.2 chose.
vec4 decode_compact_quaternion(uvec4 v) {
  return decode_compact_frame(v.z, ((v.y >> 16) & VERSOR_COMPACT_FLAG_NEGATED) != 0u);
}

// A UV pair (u in the low 16 bits); range: xy origin, zw step.
vec2 decode_compact_uv(uint packed, vec4 range) {
  precise vec2 uv = range.xy + vec2(uvec2(packed & 0xffffu, packed >> 16)) * range.zw;
  return uv;
}

#endif
