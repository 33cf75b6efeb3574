// A Mesh in device storage buffers. The quaternion pipeline reads the compact vertex stream
// (geometry/compact_vertices.h: 16 bytes per vertex with one UV set), which every GpuMesh has,
// with its index buffer (16-bit where the vertex count allows). Float streams, in the chapter's
// layout (section 2.7.2: position.xyz with the handedness in w, 16 bytes, and the frame
// quaternion, 16 bytes, plus 8 per UV set), and the reference pipeline's NORMAL and TANGENT are
// uploaded only for what draws or computes with them (MeshStreams).
#pragma once

#include <array>
#include <cstdint>

#include "versor/geometry/compact_vertices.h"
#include "versor/geometry/mesh.h"
#include "versor/gpu/buffer.h"

namespace versor::render {

// The vertex format the quaternion pipeline draws static meshes from (compact_vertices.h).
using versor::VertexFormat;

// Streams a GpuMesh holds beside the indices.
struct MeshStreams {
  bool compact = true;          // the compact stream and its ranges (absent only in the float
                                // format, which reads none of it)
  bool float_vertices = false;  // positions, frames, UVs, colours in float: the float vertex
                                // format, the skinning and morph passes' inputs, the reference
                                // pipeline
  bool reference = false;       // NORMAL and TANGENT: the reference pipeline, its skinning, morphs
  bool covers(const MeshStreams& other) const {
    return (float_vertices || !other.float_vertices) && (reference || !other.reference) &&
           (compact || !other.compact);
  }
};

struct GpuMesh {
  // Always there.
  gpu::Buffer compact;  // uvec4 per vertex (shared/compact_vertex.h)
  // uint per vertex: TEXCOORD_1 onwards (compact_uvs[n - 1] is TEXCOORD_n), empty where the mesh
  // has none.
  std::array<gpu::Buffer, kUvSetCount - 1> compact_uvs;
  gpu::Buffer compact_ranges;  // uniform GpuCompactRanges
  gpu::Buffer indices;         // triangle list, index_type
  VkIndexType index_type = VK_INDEX_TYPE_UINT32;
  // The vertex streams in float, by VertexStream (buffer()), each empty until uploaded:
  //   COLOR_0            vec4, linear RGBA, where the mesh has it; white where it has none, with
  //                      the float vertices
  // MeshStreams::float_vertices:
  //   POSITION           vec4: xyz, handedness w
  //   tangent frame      vec4: quaternion (x, y, z, w)
  //   TEXCOORD_n         vec2, or TEXCOORD_0 again where the mesh lacks set n
  // MeshStreams::reference, the same frames as vectors:
  //   reference NORMAL   vec4: normal xyz
  //   reference TANGENT  vec4: tangent xyz, w = handedness
  // The skin influence streams stay empty: the influences are interleaved per vertex below.
  std::array<gpu::Buffer, kVertexStreamCount> stream_buffers;
  gpu::Buffer& buffer(VertexStream s) { return stream_buffers[size_t(s)]; }
  const gpu::Buffer& buffer(VertexStream s) const { return stream_buffers[size_t(s)]; }
  // Skinned meshes only (empty otherwise). With the compact stream: per vertex and influence
  // set one uint of four 8-bit joints (two of 16-bit joints when wide_joints) and one of four
  // unorm8 weights (shared/skinning.h), what the dual-quaternion pass reads. With the float
  // vertices: two uvec4 of joints and two vec4 of weights per vertex, JOINTS_0/WEIGHTS_0 then
  // JOINTS_1/WEIGHTS_1 (zero weights when the mesh has one set), what linear blending reads.
  gpu::Buffer compact_joints;
  gpu::Buffer compact_weights;
  bool wide_joints = false;
  gpu::Buffer joints;
  gpu::Buffer weights;
  uint32_t influence_sets = 0;  // 1 or 2: whether the second set holds anything
  // Morphed meshes only: the targets' deltas as shared/morph.h lays them out.
  gpu::Buffer morph_deltas;
  uint32_t target_count = 0;
  uint32_t index_count = 0;
  uint32_t vertex_count = 0;
  MeshStreams streams;  // which of the optional streams are there
  // Bytes of vertex data on the device (every vertex buffer above, not the indices).
  VkDeviceSize vertex_bytes() const;
  VkDeviceSize index_bytes() const { return indices.size(); }
};

// Uploads a mesh with `streams`; validates it first (throws versor::Error naming the mesh when
// invalid). Morphed meshes always get their float vertices and NORMAL and TANGENT (the morph pass
// reads float and writes both pipelines' outputs); skinned ones read the compact stream where
// there is one.
GpuMesh upload_mesh(gpu::Context& context, const Mesh& mesh, MeshStreams streams = {});

// Uploads the streams of `streams` that `gpu_mesh` lacks. Precondition: `gpu_mesh` was uploaded
// from `mesh`.
void add_streams(gpu::Context& context, GpuMesh& gpu_mesh, const Mesh& mesh, MeshStreams streams);

}  // namespace versor::render
