#include "versor/render/resources/gpu_mesh.h"

#include <limits>
#include <vector>

#include "versor/geometry/compact_vertices.h"

namespace versor::render {

namespace {

constexpr VkBufferUsageFlags kStorage = VK_BUFFER_USAGE_STORAGE_BUFFER_BIT;
// The skinning shaders read every set of a vertex's influences (shared/skinning.h).
static_assert(kInfluenceSetCount == 2, "the skinning passes read two influence sets per vertex");

template <class T>
gpu::Buffer storage(gpu::Context& context, const std::vector<T>& items, const std::string& name) {
  return gpu::create_buffer_with_data(context, std::span<const T>(items), kStorage, name);
}

void upload_float_influences(gpu::Context& context, GpuMesh& out, const Mesh& mesh) {
  constexpr size_t kSets = kInfluenceSetCount;
  std::vector<glm::uvec4> joints(kSets * mesh.vertex_count(), glm::uvec4(0));
  std::vector<vec4> weights(kSets * mesh.vertex_count(), vec4(0.0f));
  for (size_t set = 0; set < mesh.influence_set_count(); ++set) {
    for (size_t v = 0; v < mesh.vertex_count(); ++v) {
      joints[kSets * v + set] = glm::uvec4(mesh.influences[set].joints[v]);
      weights[kSets * v + set] = mesh.influences[set].weights[v];
    }
  }
  out.joints = storage(context, joints, mesh.name + " joints");
  out.weights = storage(context, weights, mesh.name + " weights");
}

void upload_float_vertices(gpu::Context& context, GpuMesh& out, const Mesh& mesh) {
  std::vector<vec4> positions(mesh.vertex_count());
  std::vector<vec4> frames(mesh.vertex_count());
  for (size_t v = 0; v < mesh.vertex_count(); ++v) {
    positions[v] = vec4(mesh.positions[v], mesh.tangent_frames[v].handedness);
    frames[v] = to_vec4(mesh.tangent_frames[v].rotation);
  }
  out.buffer(VertexStream::position) = storage(context, positions, mesh.name + " positions");
  out.buffer(VertexStream::tangent_frame) = storage(context, frames, mesh.name + " frames");
  for (size_t set = 0; set < kUvSetCount; ++set) {
    const std::vector<vec2>& uvs = mesh.uv_sets[set].empty() ? mesh.uv_sets[0] : mesh.uv_sets[set];
    out.buffer(uv_stream(set)) =
        storage(context, uvs, mesh.name + " uvs" + (set == 0 ? "" : std::to_string(set)));
  }
  // The float readers (the float format, the reference pipeline) take COLOR_0 as it is.
  gpu::Buffer& colors = out.buffer(VertexStream::color);
  if (mesh.colors.empty() && colors.handle() == VK_NULL_HANDLE)
    colors = storage(context, std::vector<vec4>(mesh.vertex_count(), vec4(1.0f)),
                     mesh.name + " colours (white)");
  if (mesh.skinned()) upload_float_influences(context, out, mesh);
  out.streams.float_vertices = true;
}

// The reference pipeline reads the source's own NORMAL and TANGENT when the mesh kept them, so
// that it shares nothing with the quaternion path; otherwise (older .vsr files) the frames'.
void upload_reference(gpu::Context& context, GpuMesh& out, const Mesh& mesh) {
  std::vector<vec4> normals(mesh.vertex_count()), tangents(mesh.vertex_count());
  for (size_t v = 0; v < mesh.vertex_count(); ++v) {
    const ReferenceVectors r = reference_vectors(mesh, v);
    normals[v] = vec4(r.normal, 0.0f);
    tangents[v] = r.tangent;
  }
  out.buffer(VertexStream::reference_normal) = storage(context, normals, mesh.name + " normals");
  out.buffer(VertexStream::reference_tangent) = storage(context, tangents, mesh.name + " tangents");
  out.streams.reference = true;
}

// The compact influences, interleaved per vertex: set 0, then set 1 where the mesh has it.
void upload_compact_influences(gpu::Context& context, GpuMesh& out, const Mesh& mesh,
                               const CompactVertices& compact) {
  const bool wide = compact.wide_joints();
  const size_t sets = mesh.influence_set_count();
  std::vector<uint32_t> joints, weights;
  for (size_t v = 0; v < mesh.vertex_count(); ++v) {
    for (size_t s = 0; s < sets; ++s) {
      const u16vec4 j = mesh.influences[s].joints[v];
      if (wide) {
        joints.push_back(uint32_t(j.x) | uint32_t(j.y) << 16);
        joints.push_back(uint32_t(j.z) | uint32_t(j.w) << 16);
      } else {
        joints.push_back(uint32_t(j.x) | uint32_t(j.y) << 8 | uint32_t(j.z) << 16 |
                         uint32_t(j.w) << 24);
      }
      const uint8_t* w = &compact.influences[s].weights[4 * v];
      weights.push_back(uint32_t(w[0]) | uint32_t(w[1]) << 8 | uint32_t(w[2]) << 16 |
                        uint32_t(w[3]) << 24);
    }
  }
  out.compact_joints = storage(context, joints, mesh.name + " compact joints");
  out.compact_weights = storage(context, weights, mesh.name + " compact weights");
  out.wide_joints = wide;
}

void upload_compact(gpu::Context& context, GpuMesh& out, const Mesh& mesh) {
  const CompactVertices compact = compact_vertices(mesh);
  shader::GpuCompactRanges ranges = compact.ranges;
  for (size_t s = 1, stream = 0; s < kUvSetCount; ++s) {
    if (mesh.uv_sets[s].empty()) continue;
    ranges.streams.x |= 1u << (s - 1);
    out.compact_uvs[s - 1] = storage(context, compact.extra_uvs[stream++],
                                     mesh.name + " compact uvs" + std::to_string(s));
  }
  ranges.streams.y = mesh.colors.empty() ? 0u : 1u;
  out.compact = storage(context, compact.vertices, mesh.name + " compact vertices");
  if (mesh.skinned()) upload_compact_influences(context, out, mesh, compact);
  out.compact_ranges = gpu::create_buffer_with_data(
      context, std::span<const shader::GpuCompactRanges>(&ranges, 1),
      VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, mesh.name + " compact ranges");
}

void upload_indices(gpu::Context& context, GpuMesh& out, const Mesh& mesh) {
  const std::string name = mesh.name + " indices";
  constexpr VkBufferUsageFlags usage = VK_BUFFER_USAGE_INDEX_BUFFER_BIT;
  if (mesh.vertex_count() <= size_t(std::numeric_limits<uint16_t>::max()) + 1) {
    const std::vector<uint16_t> narrow(mesh.indices.begin(), mesh.indices.end());
    out.indices =
        gpu::create_buffer_with_data(context, std::span<const uint16_t>(narrow), usage, name);
    out.index_type = VK_INDEX_TYPE_UINT16;
  } else {
    out.indices =
        gpu::create_buffer_with_data(context, std::span<const uint32_t>(mesh.indices), usage, name);
    out.index_type = VK_INDEX_TYPE_UINT32;
  }
}

}  // namespace

VkDeviceSize GpuMesh::vertex_bytes() const {
  VkDeviceSize bytes = 0;
  const auto add = [&](const gpu::Buffer& b) {
    bytes += b.handle() != VK_NULL_HANDLE ? b.size() : 0;
  };
  for (const gpu::Buffer& b : compact_uvs) add(b);
  for (const gpu::Buffer& b : stream_buffers) add(b);
  for (const gpu::Buffer* b :
       {&compact, &compact_joints, &compact_weights, &joints, &weights, &morph_deltas})
    add(*b);
  return bytes;
}

void add_streams(gpu::Context& context, GpuMesh& gpu_mesh, const Mesh& mesh, MeshStreams streams) {
  if (streams.float_vertices && !gpu_mesh.streams.float_vertices)
    upload_float_vertices(context, gpu_mesh, mesh);
  if (streams.reference && !gpu_mesh.streams.reference) upload_reference(context, gpu_mesh, mesh);
}

GpuMesh upload_mesh(gpu::Context& context, const Mesh& mesh, MeshStreams streams) {
  validate(mesh);
  GpuMesh gpu_mesh;
  gpu_mesh.streams.compact = streams.compact;
  if (streams.compact) {
    upload_compact(context, gpu_mesh, mesh);
  } else {  // a valid uniform for the layout; nothing reads it
    const shader::GpuCompactRanges none{};
    gpu_mesh.compact_ranges = gpu::create_buffer_with_data(
        context, std::span<const shader::GpuCompactRanges>(&none, 1),
        VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, mesh.name + " compact ranges (unused)");
  }
  upload_indices(context, gpu_mesh, mesh);
  if (!mesh.colors.empty())
    gpu_mesh.buffer(VertexStream::color) = storage(context, mesh.colors, mesh.name + " colours");
  streams.float_vertices = streams.float_vertices || !streams.compact;
  add_streams(context, gpu_mesh, mesh, streams);
  gpu_mesh.influence_sets = uint32_t(mesh.influence_set_count());
  if (mesh.morphed()) {
    const size_t n = mesh.vertex_count();
    std::vector<vec4> deltas(3 * n * mesh.targets.size(), vec4(0.0f));
    for (size_t k = 0; k < mesh.targets.size(); ++k) {
      const MorphTarget& target = mesh.targets[k];
      for (size_t v = 0; v < n; ++v) {
        const size_t at = 3 * (k * n + v);
        if (!target.positions.empty()) deltas[at] = vec4(target.positions[v], 0.0f);
        if (!target.normals.empty()) deltas[at + 1] = vec4(target.normals[v], 0.0f);
        if (!target.tangents.empty()) deltas[at + 2] = vec4(target.tangents[v], 0.0f);
      }
    }
    gpu_mesh.morph_deltas = storage(context, deltas, mesh.name + " morph deltas");
    gpu_mesh.target_count = uint32_t(mesh.targets.size());
  }
  gpu_mesh.index_count = static_cast<uint32_t>(mesh.indices.size());
  gpu_mesh.vertex_count = static_cast<uint32_t>(mesh.vertex_count());
  return gpu_mesh;
}

}  // namespace versor::render
