// A triangle mesh in the quaternion layout the chapter describes (section 2.5.2): per vertex a
// position, a tangent frame (quaternion + handedness) and texture coordinates; no normal or
// tangent vectors. Skin influences are optional.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include <glm/gtc/type_precision.hpp>

#include "versor/math/tangent_frame.h"

namespace versor {

using glm::u16vec4;

// A glTF morph target: per-vertex displacements of the position, the normal and the tangent,
// each empty when the target leaves that attribute alone (morphing.h applies them).
struct MorphTarget {
  std::vector<vec3> positions, normals, tangents;
};

// The texture coordinate sets a mesh carries, TEXCOORD_0 to TEXCOORD_(kUvSetCount - 1). The GPU
// side follows it in shaders/shared (the UV bindings and GpuCompactRanges::uv_ranges).
inline constexpr size_t kUvSetCount = 4;

// "TEXCOORD_n", the glTF name of UV set n, as messages name it.
inline std::string uv_set_name(size_t set) {
  return "TEXCOORD_" + std::to_string(set);
}

// The sets of four skin influences a mesh carries, JOINTS_n / WEIGHTS_n for n below this (the
// skinning pass reads two per vertex, shared/skinning.h).
inline constexpr size_t kInfluenceSetCount = 2;

// One set of four skin influences per vertex: JOINTS_n and WEIGHTS_n, both empty when absent.
struct InfluenceSet {
  std::vector<u16vec4> joints;
  std::vector<vec4> weights;
};

struct Mesh {
  std::string name;
  std::vector<vec3> positions;
  std::vector<TangentFrame> tangent_frames;
  // TEXCOORD_n by set number n. Set 0 has one per vertex (zeros when the source has none); the
  // others are empty when absent.
  std::array<std::vector<vec2>, kUvSetCount> uv_sets;
  std::vector<vec4> colors;  // COLOR_0, linear RGBA; empty when absent (white)
  // Skin influences by set number n: set 0 when the mesh is skinned, set 1 only with set 0.
  std::array<InfluenceSet, kInfluenceSetCount> influences;
  // The frame as the source gave it, for the reference (TBN) pipeline only, which must not depend
  // on the quaternions: NORMAL and TANGENT (w = handedness) as read, generated or made flat.
  // Empty when unknown (the reference pipeline then derives them from the frames).
  std::vector<vec3> reference_normals;
  std::vector<vec4> reference_tangents;
  std::vector<uint32_t> indices;  // triangle list, counter-clockwise seen from the normal side
  // Morph targets and the mesh's own weights for them (glTF mesh.weights; zeros when it has none).
  std::vector<MorphTarget> targets;
  std::vector<float> target_weights;

  size_t vertex_count() const { return positions.size(); }
  size_t triangle_count() const { return indices.size() / 3; }
  bool skinned() const { return !influences[0].joints.empty(); }
  // Influence sets with values: 0 (not skinned), 1 or 2.
  size_t influence_set_count() const;
  bool morphed() const { return !targets.empty(); }
};

// The per-vertex streams of a mesh, in the order for_each_vertex_stream visits them. POSITION,
// the tangent frame and TEXCOORD_0 have one value per vertex; the others are empty when absent.
enum class VertexStream : uint8_t {
  position,
  tangent_frame,
  uv0,  // uv0 + n: TEXCOORD_n, for n below kUvSetCount
  color = uv0 + kUvSetCount,
  joints0,  // joints0 + 2n: JOINTS_n, joints0 + 2n + 1: WEIGHTS_n, for n below kInfluenceSetCount
  reference_normal = joints0 + 2 * kInfluenceSetCount,
  reference_tangent,
};

inline constexpr size_t kVertexStreamCount = size_t(VertexStream::reference_tangent) + 1;

// The stream of TEXCOORD_n.
constexpr VertexStream uv_stream(size_t set) {
  return VertexStream(size_t(VertexStream::uv0) + set);
}
// The streams of JOINTS_n and WEIGHTS_n.
constexpr VertexStream joints_stream(size_t set) {
  return VertexStream(size_t(VertexStream::joints0) + 2 * set);
}
constexpr VertexStream weights_stream(size_t set) {
  return VertexStream(size_t(joints_stream(set)) + 1);
}
// Whether every vertex has a value in the stream (else it may be empty).
constexpr bool stream_always_present(VertexStream s) {
  return s == VertexStream::position || s == VertexStream::tangent_frame || s == VertexStream::uv0;
}
// The stream's name in messages: glTF's attribute name where it has one ("TEXCOORD_1",
// "JOINTS_0"), else what it is ("tangent frame", "reference NORMAL").
std::string vertex_stream_name(VertexStream s);

// Calls f(stream, values...) once for each per-vertex stream of the meshes, the same stream of
// each mesh side by side, in VertexStream order: positions, frames, every UV set, colours, both
// sets of skin influences and the reference vectors (morph target deltas are per target; see
// for_each_target_stream). An absent stream is passed empty. Validating, copying, appending and
// selecting vertices go through it, so that a new stream is handled wherever vertices are.
template <class F, class... Meshes>
void for_each_vertex_stream(F&& f, Meshes&... meshes) {
  f(VertexStream::position, meshes.positions...);
  f(VertexStream::tangent_frame, meshes.tangent_frames...);
  for (size_t set = 0; set < kUvSetCount; ++set) f(uv_stream(set), meshes.uv_sets[set]...);
  f(VertexStream::color, meshes.colors...);
  for (size_t set = 0; set < kInfluenceSetCount; ++set) {
    f(joints_stream(set), meshes.influences[set].joints...);
    f(weights_stream(set), meshes.influences[set].weights...);
  }
  f(VertexStream::reference_normal, meshes.reference_normals...);
  f(VertexStream::reference_tangent, meshes.reference_tangents...);
}

// Calls f(name, deltas...) for each stream of the morph targets (POSITION, NORMAL and TANGENT
// deltas), the same stream of each target side by side.
template <class F, class... Targets>
void for_each_target_stream(F&& f, Targets&... targets) {
  f("POSITION", targets.positions...);
  f("NORMAL", targets.normals...);
  f("TANGENT", targets.tangents...);
}

// Keeps the entries of one vertex stream at `picked`, in that order (entry i becomes
// values[picked[i]]); an absent (empty) stream stays empty. Precondition: every picked index is
// below values.size() when values is not empty.
template <class T>
void pick_vertices(std::vector<T>& values, const std::vector<uint32_t>& picked) {
  if (values.empty()) return;
  std::vector<T> out;
  out.reserve(picked.size());
  for (const uint32_t v : picked) out.push_back(values[v]);
  values = std::move(out);
}

// The NORMAL and TANGENT (w: handedness) of vertex v as the reference pipeline reads them: the
// source's own when the mesh kept them, otherwise those of the vertex's frame.
struct ReferenceVectors {
  vec3 normal;
  vec4 tangent;
};
ReferenceVectors reference_vectors(const Mesh& mesh, size_t v);

struct Bounds {
  vec3 min{0.0f};
  vec3 max{0.0f};
};

// Throws versor::Error naming the mesh and the first problem found: attribute arrays of different
// lengths, no triangles, an index count not a multiple of 3, an index out of range, a position,
// UV or weight that is not finite, a frame quaternion that is not unit length or a handedness
// not +-1.
void validate(const Mesh& mesh);

// Axis-aligned bounds of the positions. Precondition: the mesh has vertices.
Bounds bounds(const Mesh& mesh);

// Appends `part` to `mesh`, offsetting its indices. Both must have the same optional attributes.
void append(Mesh& mesh, const Mesh& part);

// Appends a copy of vertex v (every attribute) and returns its index.
uint32_t append_vertex_copy(Mesh& mesh, uint32_t v);

// Appends the vertex half-way between a and b and returns its index: position, UVs and colours
// averaged, frame quaternion normalize(q_a + q_b) (the plain sum, which lies in the 4D hemisphere
// of both whenever q_a != -q_b; see hemisphere.h), handedness of a, skin influences of both ends
// merged with half weight each, the four largest kept per set and renormalized.
uint32_t append_midpoint(Mesh& mesh, uint32_t a, uint32_t b);

// Reverses the winding of every triangle (for mirrored instances).
void flip_winding(Mesh& mesh);

}  // namespace versor

namespace versor {

// The mesh reflected in its own x axis, for instances whose transform mirrors: positions and
// frames reflected (each frame keeps its quaternion's sign relations, so a hemisphere-consistent
// mesh stays consistent, and its handedness flips) and the winding reversed so that front faces
// stay front faces.
Mesh mirrored_x(const Mesh& mesh);

}  // namespace versor
