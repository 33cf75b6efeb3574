// A Mesh in device storage buffers, in the chapter's layout (section 2.7.2): position.xyz with the
// handedness in w (16 bytes) and the frame quaternion (16 bytes), plus the UV (8 bytes).
#pragma once

#include <cstdint>

#include "versor/geometry/mesh.h"
#include "versor/gpu/buffer.h"

namespace versor::render {

struct GpuMesh {
  gpu::Buffer positions;  // vec4: position xyz, handedness w
  gpu::Buffer frames;     // vec4: quaternion (x, y, z, w)
  gpu::Buffer uvs;        // vec2: TEXCOORD_0
  gpu::Buffer uvs1;       // vec2: TEXCOORD_1, or TEXCOORD_0 again when the mesh has one set
  gpu::Buffer uvs2;       // vec2: TEXCOORD_2, or TEXCOORD_0 again
  gpu::Buffer uvs3;       // vec2: TEXCOORD_3, or TEXCOORD_0 again
  gpu::Buffer colors;     // vec4: COLOR_0, linear RGBA (white when the mesh has none)
  gpu::Buffer indices;    // uint32 triangle list
  // For the reference pipeline only: the same frames as NORMAL and TANGENT vectors.
  gpu::Buffer normals;   // vec4: normal xyz
  gpu::Buffer tangents;  // vec4: tangent xyz, w = handedness
  // Skinned meshes only (empty otherwise): two uvec4 of joints and two vec4 of weights per
  // vertex, JOINTS_0/WEIGHTS_0 then JOINTS_1/WEIGHTS_1 (zero weights when the mesh has one set).
  gpu::Buffer joints;
  gpu::Buffer weights;
  uint32_t influence_sets = 0;  // 1 or 2: whether the second uvec4/vec4 holds anything
  // Morphed meshes only: the targets' deltas as shared/morph.h lays them out.
  gpu::Buffer morph_deltas;
  uint32_t target_count = 0;
  uint32_t index_count = 0;
  uint32_t vertex_count = 0;
};

// Uploads a mesh; validates it first (throws versor::Error naming the mesh when invalid).
GpuMesh upload_mesh(gpu::Context& context, const Mesh& mesh);

}  // namespace versor::render
