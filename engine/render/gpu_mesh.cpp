#include "versor/render/gpu_mesh.h"

#include <vector>

namespace versor::render {

GpuMesh upload_mesh(gpu::Context& context, const Mesh& mesh) {
  validate(mesh);
  std::vector<vec4> positions(mesh.vertex_count());
  std::vector<vec4> frames(mesh.vertex_count());
  for (size_t v = 0; v < mesh.vertex_count(); ++v) {
    positions[v] = vec4(mesh.positions[v], mesh.frames[v].handedness);
    frames[v] = to_vec4(mesh.frames[v].rotation);
  }
  const VkBufferUsageFlags storage = VK_BUFFER_USAGE_STORAGE_BUFFER_BIT;
  GpuMesh gpu_mesh;
  gpu_mesh.positions = gpu::create_buffer_with_data(context, std::span<const vec4>(positions),
                                                    storage, mesh.name + " positions");
  gpu_mesh.frames = gpu::create_buffer_with_data(context, std::span<const vec4>(frames), storage,
                                                 mesh.name + " frames");
  gpu_mesh.uvs = gpu::create_buffer_with_data(context, std::span<const vec2>(mesh.uvs), storage,
                                              mesh.name + " uvs");
  gpu_mesh.uvs1 = gpu::create_buffer_with_data(
      context, std::span<const vec2>(mesh.uvs1.empty() ? mesh.uvs : mesh.uvs1), storage,
      mesh.name + " uvs1");
  gpu_mesh.uvs2 = gpu::create_buffer_with_data(
      context, std::span<const vec2>(mesh.uvs2.empty() ? mesh.uvs : mesh.uvs2), storage,
      mesh.name + " uvs2");
  gpu_mesh.uvs3 = gpu::create_buffer_with_data(
      context, std::span<const vec2>(mesh.uvs3.empty() ? mesh.uvs : mesh.uvs3), storage,
      mesh.name + " uvs3");
  gpu_mesh.colors = gpu::create_buffer_with_data(
      context,
      std::span<const vec4>(mesh.colors.empty() ? std::vector<vec4>(mesh.vertex_count(), vec4(1.0f))
                                                : mesh.colors),
      storage, mesh.name + " colours");
  gpu_mesh.indices =
      gpu::create_buffer_with_data(context, std::span<const uint32_t>(mesh.indices),
                                   VK_BUFFER_USAGE_INDEX_BUFFER_BIT, mesh.name + " indices");
  // The reference pipeline reads the source's own NORMAL and TANGENT when the mesh kept them, so
  // that it shares nothing with the quaternion path; otherwise (older .vsr files) the frames'.
  std::vector<vec4> normals(mesh.vertex_count()), tangents(mesh.vertex_count());
  for (size_t v = 0; v < mesh.vertex_count(); ++v) {
    const ReferenceVectors r = reference_vectors(mesh, v);
    normals[v] = vec4(r.normal, 0.0f);
    tangents[v] = r.tangent;
  }
  gpu_mesh.normals = gpu::create_buffer_with_data(context, std::span<const vec4>(normals), storage,
                                                  mesh.name + " normals");
  gpu_mesh.tangents = gpu::create_buffer_with_data(context, std::span<const vec4>(tangents),
                                                   storage, mesh.name + " tangents");
  if (mesh.skinned()) {
    std::vector<glm::uvec4> joints(2 * mesh.vertex_count(), glm::uvec4(0));
    std::vector<vec4> weights(2 * mesh.vertex_count(), vec4(0.0f));
    for (size_t v = 0; v < mesh.vertex_count(); ++v) {
      joints[2 * v] = glm::uvec4(mesh.joints[v]);
      weights[2 * v] = mesh.weights[v];
      if (!mesh.joints1.empty()) {
        joints[2 * v + 1] = glm::uvec4(mesh.joints1[v]);
        weights[2 * v + 1] = mesh.weights1[v];
      }
    }
    gpu_mesh.influence_sets = mesh.joints1.empty() ? 1u : 2u;
    gpu_mesh.joints = gpu::create_buffer_with_data(context, std::span<const glm::uvec4>(joints),
                                                   storage, mesh.name + " joints");
    gpu_mesh.weights = gpu::create_buffer_with_data(context, std::span<const vec4>(weights),
                                                    storage, mesh.name + " weights");
  }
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
    gpu_mesh.morph_deltas = gpu::create_buffer_with_data(context, std::span<const vec4>(deltas),
                                                         storage, mesh.name + " morph deltas");
    gpu_mesh.target_count = uint32_t(mesh.targets.size());
  }
  gpu_mesh.index_count = static_cast<uint32_t>(mesh.indices.size());
  gpu_mesh.vertex_count = static_cast<uint32_t>(mesh.vertex_count());
  return gpu_mesh;
}

}  // namespace versor::render
