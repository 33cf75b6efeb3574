#include "versor/scene/levels_of_detail.h"

#include <set>
#include <string>

namespace versor {

namespace {

// The simplifier's error is an estimate, not a bound: the original vertices were measured up to
// 2.3 times as far from a level's surface (tests/geometry/lod_chain_test.cpp). A level's listed
// error is the estimate times this, so that its projected error is not understated.
constexpr float kErrorMargin = 3.0f;

void add_stats(HemisphereStats& sum, const HemisphereStats& s) {
  sum.vertices_before += s.vertices_before;
  sum.vertices_after += s.vertices_after;
  sum.faces_before += s.faces_before;
  sum.faces_after += s.faces_after;
  for (size_t n = 0; n < sum.triangles_by_negative_pairs.size(); ++n)
    sum.triangles_by_negative_pairs[n] += s.triangles_by_negative_pairs[n];
  sum.odd_triangles += s.odd_triangles;
  sum.cloned_vertices += s.cloned_vertices;
  sum.edge_splits += s.edge_splits;
  sum.removed_degenerate_triangles += s.removed_degenerate_triangles;
  sum.mixed_handedness_triangles += s.mixed_handedness_triangles;
}

}  // namespace

LevelsOfDetailReport add_levels_of_detail(Scene& scene, const LodOptions& options) {
  LevelsOfDetailReport report;
  std::set<uint32_t> drawn;
  for (const Instance& instance : scene.instances) drawn.insert(instance.mesh);
  scene.levels_of_detail.resize(scene.meshes.size());
  for (const uint32_t m : drawn) {
    if (m >= scene.meshes.size() || !scene.levels_of_detail[m].empty()) continue;
    const Mesh& mesh = scene.meshes[m];
    if (mesh.skinned() || mesh.morphed()) continue;
    std::vector<LodLevel> chain = build_lod_chain(mesh, options);
    if (chain.size() < 2) continue;
    ++report.meshes;
    report.triangles += mesh.triangle_count();
    std::vector<MeshLevel> levels;
    for (size_t k = 1; k < chain.size(); ++k) {
      chain[k].mesh.name = scene.meshes[m].name + " lod " + std::to_string(k);
      report.level_triangles += chain[k].mesh.triangle_count();
      add_stats(report.hemisphere, chain[k].hemisphere);
      levels.push_back({uint32_t(scene.meshes.size()), chain[k].error * kErrorMargin});
      scene.meshes.push_back(std::move(chain[k].mesh));  // `mesh` may dangle from here on
      ++report.levels;
    }
    scene.levels_of_detail[m] = std::move(levels);
  }
  scene.levels_of_detail.resize(scene.meshes.size());
  return report;
}

}  // namespace versor
