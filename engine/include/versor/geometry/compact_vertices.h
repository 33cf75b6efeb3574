// The compact vertex stream: the chapter's bandwidth case cashed in. Per vertex, the quaternion
// pipeline reads 16 bytes with one UV set (4 more per further set) instead of 48 in float:
// position as three unorm16 within the mesh's bounds, the handedness and the quaternion's sign in
// the position's fourth 16 bits, the tangent frame in 32 bits (compact_frame.h: smallest three
// with the sign kept, so that Algorithm 2.2's hemisphere choice survives), and each UV set as two
// unorm16 within that set's range (so UVs outside [0, 1] survive). Skin influences: joints as
// 8-bit indices (16-bit when a joint index exceeds 255) and weights as unorm8 whose four codes sum
// to exactly 255. The bit layout is shaders/shared/compact_vertex.h.
#pragma once

#include <cstdint>
#include <type_traits>
#include <vector>

#include "shared/compact_vertex.h"
#include "versor/geometry/mesh.h"
#include "versor/math/compact_frame.h"

namespace versor {

// How vertices are stored on the device and in .vsr files: the compact stream, or the chapter's
// float layout (section 2.7.2), kept for comparison.
enum class VertexFormat { compact, float32 };
const char* to_string(VertexFormat format);  // "compact", "float"

struct CompactVertex {
  uint16_t position[3];  // unorm16 codes within CompactVertices::ranges
  uint16_t flags;        // VERSOR_COMPACT_FLAG_*
  uint32_t frame;        // CompactFrame.bits
  uint16_t uv[2];        // TEXCOORD_0 codes
};
static_assert(sizeof(CompactVertex) == VERSOR_COMPACT_VERTEX_BYTES);
static_assert(std::extent_v<decltype(shader::GpuCompactRanges::uv_ranges)> == kUvSetCount);

struct CompactInfluences {
  bool wide_joints = false;           // joints are 16-bit (an index above 255)
  std::vector<uint8_t> joints;        // 4 per vertex (8-bit joints), else empty
  std::vector<uint16_t> joints_wide;  // 4 per vertex (16-bit joints), else empty
  std::vector<uint8_t> weights;       // 4 per vertex, unorm8, each vertex's four sum to 255
};

struct CompactVertices {
  shader::GpuCompactRanges ranges{};
  std::vector<CompactVertex> vertices;
  std::vector<std::vector<uint32_t>> extra_uvs;  // TEXCOORD_1.. present in the mesh, in set order
  // JOINTS_n / WEIGHTS_n by set n, each empty when the mesh has no such set.
  std::array<CompactInfluences, kInfluenceSetCount> influences;

  size_t vertex_count() const { return vertices.size(); }
  // Whether any set's joints are 16-bit (the GPU then reads every set's joints as 16-bit).
  bool wide_joints() const;
  // Bytes per vertex of the streams the quaternion pipeline reads: vertex, further UVs, skin.
  size_t bytes_per_vertex() const;
};

// Bytes per vertex of the same streams in float (the chapter's layout, section 2.7.2): position
// + handedness 16, quaternion 16, 8 per UV set, 32 per set of four skin influences.
size_t float_vertex_bytes(const Mesh& mesh);

// Encodes `mesh`'s vertices. Precondition: validate(mesh) passes (unit quaternions, finite values).
CompactVertices compact_vertices(const Mesh& mesh);

// One vertex's position and one packed UV pair (u low 16 bits; range: xy origin, zw step), decoded
// as the GPU does (shaders/compact_vertex.glsl).
vec3 decode_compact_position(const CompactVertex& vertex, const shader::GpuCompactRanges& ranges);
vec2 decode_compact_uv(uint32_t packed, const vec4& range);

// What the GPU decodes, on the CPU: the mesh with positions, frames, UVs and weights replaced by
// their decoded values (everything else, such as indices, as in `mesh`). Precondition: `compact`
// was made from `mesh`.
Mesh decode_compact_vertices(const Mesh& mesh, const CompactVertices& compact);

// How far decoding moves each attribute, over every vertex of a mesh.
struct CompactEncodingError {
  double max_normal_degrees = 0.0;
  double max_tangent_degrees = 0.0;
  double max_position_steps = 0.0;  // largest position error in quantization steps
  double max_position = 0.0;        // in the mesh's units
  double max_uv_steps = 0.0;        // as the position, over every UV set
  double max_uv = 0.0;
  // Coordinates off by more than half a step plus two float ulps of the coordinate (the rounding
  // of origin + code * step, which dominates only for meshes far smaller than their offset, where
  // a step is a few ulps); must be 0.
  size_t positions_beyond_half_step = 0, uvs_beyond_half_step = 0;
  double max_weight = 0.0;             // largest change of a skin weight
  size_t handedness_changes = 0;       // must be 0
  size_t quaternion_sign_changes = 0;  // decoded quaternion in the other 4D hemisphere; must be 0
};
CompactEncodingError measure_compact_error(const Mesh& mesh, const CompactVertices& compact);

}  // namespace versor
