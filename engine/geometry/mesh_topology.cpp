#include "versor/geometry/mesh_topology.h"

#include <algorithm>
#include <cstring>
#include <map>
#include <unordered_map>

namespace versor {

namespace {

struct PositionKey {
  uint32_t bits[3];
  bool operator==(const PositionKey& o) const {
    return std::memcmp(bits, o.bits, sizeof(bits)) == 0;
  }
};

struct PositionKeyHash {
  size_t operator()(const PositionKey& k) const {
    uint64_t h = 1469598103934665603ull;
    for (uint32_t b : k.bits) h = (h ^ b) * 1099511628211ull;
    return static_cast<size_t>(h);
  }
};

PositionKey key_of(const vec3& p) {
  PositionKey k;
  // +0.0f: -0.0 and 0.0 are the same point.
  const vec3 q = p + vec3(0.0f);
  std::memcpy(k.bits, &q, sizeof(k.bits));
  return k;
}

float distance_to_segment(const vec3& p, const vec3& a, const vec3& b) {
  const vec3 ab = b - a;
  const float t = glm::clamp(glm::dot(p - a, ab) / std::max(glm::dot(ab, ab), 1e-30f), 0.0f, 1.0f);
  return glm::length(p - (a + t * ab));
}

}  // namespace

std::vector<uint32_t> weld_by_position(const Mesh& mesh) {
  std::unordered_map<PositionKey, uint32_t, PositionKeyHash> ids;
  std::vector<uint32_t> weld(mesh.vertex_count());
  for (size_t v = 0; v < mesh.vertex_count(); ++v) {
    weld[v] =
        ids.try_emplace(key_of(mesh.positions[v]), static_cast<uint32_t>(ids.size())).first->second;
  }
  return weld;
}

std::vector<WeldedEdge> boundary_edges(const Mesh& mesh, const std::vector<uint32_t>& weld) {
  std::map<std::pair<uint32_t, uint32_t>, int> uses;
  for (size_t t = 0; t < mesh.triangle_count(); ++t) {
    const uint32_t* i = &mesh.indices[3 * t];
    // A triangle with two corners at one point covers nothing and cannot open or close a gap.
    if (weld[i[0]] == weld[i[1]] || weld[i[1]] == weld[i[2]] || weld[i[2]] == weld[i[0]]) continue;
    for (int k = 0; k < 3; ++k) {
      uint32_t a = weld[i[k]], b = weld[i[(k + 1) % 3]];
      if (a > b) std::swap(a, b);
      ++uses[{a, b}];
    }
  }
  std::vector<WeldedEdge> result;
  for (const auto& [edge, count] : uses) {
    if (count == 1) result.push_back({edge.first, edge.second});
  }
  return result;
}

bool same_boundary(const Mesh& before, const Mesh& after) {
  const auto weld_before = weld_by_position(before);
  const auto weld_after = weld_by_position(after);
  // A representative position per welded id.
  const auto points = [](const Mesh& m, const std::vector<uint32_t>& weld) {
    std::vector<vec3> p(m.vertex_count());
    for (size_t v = 0; v < m.vertex_count(); ++v) p[weld[v]] = m.positions[v];
    return p;
  };
  const std::vector<vec3> p_before = points(before, weld_before);
  const std::vector<vec3> p_after = points(after, weld_after);
  const auto edges_before = boundary_edges(before, weld_before);
  const auto edges_after = boundary_edges(after, weld_after);
  const Bounds b = bounds(before);
  const float tolerance = 1e-5f * std::max(glm::length(b.max - b.min), 1e-6f);
  double length_before = 0.0, length_after = 0.0;
  for (const WeldedEdge& e : edges_before)
    length_before += glm::length(p_before[e.a] - p_before[e.b]);
  for (const WeldedEdge& e : edges_after) {
    const vec3 a = p_after[e.a], c = p_after[e.b];
    length_after += glm::length(a - c);
    const bool on_input_boundary =
        std::any_of(edges_before.begin(), edges_before.end(), [&](const WeldedEdge& o) {
          return distance_to_segment(a, p_before[o.a], p_before[o.b]) <= tolerance &&
                 distance_to_segment(c, p_before[o.a], p_before[o.b]) <= tolerance;
        });
    if (!on_input_boundary) return false;
  }
  return std::abs(length_before - length_after) <=
         double(tolerance) * double(std::max<size_t>(1, edges_after.size()));
}

}  // namespace versor
