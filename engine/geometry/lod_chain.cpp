#include "versor/geometry/lod_chain.h"

#include <meshoptimizer.h>

#include <algorithm>
#include <cmath>

namespace versor {

namespace {

// `mesh` with `indices` as its triangles and only the vertices they use, renumbered.
Mesh with_triangles(const Mesh& mesh, const std::vector<uint32_t>& indices) {
  std::vector<uint32_t> remap(mesh.vertex_count(), UINT32_MAX), kept;
  Mesh out = mesh;
  out.indices.clear();
  for (const uint32_t v : indices) {
    if (remap[v] == UINT32_MAX) {
      remap[v] = uint32_t(kept.size());
      kept.push_back(v);
    }
    out.indices.push_back(remap[v]);
  }
  for_each_vertex_stream([&](VertexStream, auto& values) { pick_vertices(values, kept); }, out);
  return out;
}

}  // namespace

std::vector<LodLevel> build_lod_chain(const Mesh& mesh, const LodOptions& options) {
  std::vector<LodLevel> chain;
  chain.push_back({mesh, 0.0f, {}});
  if (mesh.skinned() || mesh.morphed() || mesh.positions.empty()) return chain;
  const float extent =
      meshopt_simplifyScale(&mesh.positions[0].x, mesh.vertex_count(), sizeof(vec3));
  size_t triangles = mesh.triangle_count();
  for (size_t level = 1; level < options.max_levels; ++level) {
    const size_t target = size_t(float(triangles) * options.reduction) * 3;
    if (target / 3 < options.min_triangles) break;
    std::vector<uint32_t> indices(mesh.indices.size());
    float error = 0.0f;
    indices.resize(meshopt_simplify(indices.data(), mesh.indices.data(), mesh.indices.size(),
                                    &mesh.positions[0].x, mesh.vertex_count(), sizeof(vec3), target,
                                    options.max_error, 0, &error));
    // Stuck (seams and borders hold the rest) or past the error allowed: stop here.
    if (indices.size() / 3 > triangles * 9 / 10 || indices.empty()) break;
    LodLevel next{with_triangles(mesh, indices), error * extent, {}};
    next.mesh.name = mesh.name + " LOD " + std::to_string(level);
    next.hemisphere = make_hemisphere_consistent(next.mesh);
    triangles = indices.size() / 3;
    chain.push_back(std::move(next));
  }
  return chain;
}

}  // namespace versor
