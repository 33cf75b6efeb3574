#include "versor/geometry/hemisphere.h"

#include <algorithm>
#include <map>
#include <numeric>
#include <unordered_map>

#include "versor/error.h"
#include "versor/geometry/mesh_topology.h"

namespace versor {

namespace {

float pair_dot(const Mesh& mesh, uint32_t a, uint32_t b) {
  return glm::dot(mesh.tangent_frames[a].rotation, mesh.tangent_frames[b].rotation);
}

bool negative(float dot) {
  return dot < -kHemisphereTolerance;
}

uint64_t pair_key(uint32_t a, uint32_t b) {
  if (a > b) std::swap(a, b);
  return (uint64_t(a) << 32) | b;
}

struct UnionFind {
  std::vector<uint32_t> parent;
  explicit UnionFind(size_t n) : parent(n) { std::iota(parent.begin(), parent.end(), 0u); }
  uint32_t find(uint32_t x) {
    while (parent[x] != x) x = parent[x] = parent[parent[x]];
    return x;
  }
  bool unite(uint32_t a, uint32_t b) {
    a = find(a), b = find(b);
    if (a == b) return false;
    parent[a] = b;
    return true;
  }
};

// Signs (+1 / -1) per vertex that leave as few triangles as possible with two or more negative
// pairs (step 1 of hemisphere.h).
std::vector<float> choose_signs(const Mesh& mesh) {
  const size_t n = mesh.vertex_count();
  struct Edge {
    uint32_t a, b;
    float dot;
  };
  std::vector<Edge> edges;
  {
    std::unordered_map<uint64_t, bool> seen;
    for (size_t t = 0; t < mesh.triangle_count(); ++t) {
      for (int k = 0; k < 3; ++k) {
        const uint32_t a = mesh.indices[3 * t + k], b = mesh.indices[3 * t + (k + 1) % 3];
        if (a != b && seen.emplace(pair_key(a, b), true).second)
          edges.push_back({a, b, pair_dot(mesh, a, b)});
      }
    }
  }
  std::stable_sort(edges.begin(), edges.end(),
                   [](const Edge& x, const Edge& y) { return std::abs(x.dot) > std::abs(y.dot); });
  // Maximum spanning forest, then signs along it from each component's first vertex.
  UnionFind forest(n);
  std::vector<std::vector<std::pair<uint32_t, float>>> tree(n);
  for (const Edge& e : edges) {
    if (forest.unite(e.a, e.b)) {
      const float s = e.dot < 0.0f ? -1.0f : 1.0f;
      tree[e.a].push_back({e.b, s});
      tree[e.b].push_back({e.a, s});
    }
  }
  std::vector<float> sign(n, 0.0f);
  std::vector<uint32_t> stack;
  for (uint32_t root = 0; root < n; ++root) {
    if (sign[root] != 0.0f) continue;
    sign[root] = mesh.tangent_frames[root].rotation.w < 0.0f ? -1.0f : 1.0f;
    stack.push_back(root);
    while (!stack.empty()) {
      const uint32_t v = stack.back();
      stack.pop_back();
      for (const auto& [w, s] : tree[v]) {
        if (sign[w] == 0.0f) {
          sign[w] = sign[v] * s;
          stack.push_back(w);
        }
      }
    }
  }

  // Greedy improvement: flip a vertex when fewer of its triangles then need a clone.
  std::vector<std::vector<uint32_t>> triangles_of(n);
  for (size_t t = 0; t < mesh.triangle_count(); ++t) {
    for (int k = 0; k < 3; ++k)
      triangles_of[mesh.indices[3 * t + k]].push_back(static_cast<uint32_t>(t));
  }
  const auto negatives = [&](size_t t) {
    const uint32_t* i = &mesh.indices[3 * t];
    int count = 0;
    for (int k = 0; k < 3; ++k) {
      const uint32_t a = i[k], b = i[(k + 1) % 3];
      count += negative(sign[a] * sign[b] * pair_dot(mesh, a, b));
    }
    return count;
  };
  for (int pass = 0; pass < 16; ++pass) {
    size_t flips = 0;
    for (uint32_t v = 0; v < n; ++v) {
      int before = 0, after = 0;
      for (uint32_t t : triangles_of[v]) before += negatives(t) >= 2;
      sign[v] = -sign[v];
      for (uint32_t t : triangles_of[v]) after += negatives(t) >= 2;
      if (after < before) {
        ++flips;
      } else {
        sign[v] = -sign[v];
      }
    }
    if (flips == 0) break;
  }
  return sign;
}

// Before step 1 (hemisphere.h): triangles with two corners at one point cover no pixels; they
// would also list one geometric edge twice, which the edge splitting of step 3 must not see.
void remove_degenerate_triangles(Mesh& mesh, HemisphereStats& stats) {
  const std::vector<uint32_t> weld = weld_by_position(mesh);
  std::vector<uint32_t> kept;
  kept.reserve(mesh.indices.size());
  for (size_t t = 0; t < mesh.triangle_count(); ++t) {
    const uint32_t* i = &mesh.indices[3 * t];
    if (weld[i[0]] == weld[i[1]] || weld[i[1]] == weld[i[2]] || weld[i[2]] == weld[i[0]]) {
      ++stats.removed_degenerate_triangles;
    } else {
      kept.insert(kept.end(), i, i + 3);
    }
  }
  mesh.indices = std::move(kept);
  if (mesh.indices.empty()) throw Error("mesh '" + mesh.name + "': every triangle is degenerate");
}

// Step 1: the signs (chosen, or w >= 0), then the count of each triangle's negative pairs N that
// Algorithm 2.2 starts from.
void apply_signs(Mesh& mesh, const HemisphereOptions& options, HemisphereStats& stats) {
  const std::vector<float> sign =
      options.choose_signs ? choose_signs(mesh) : std::vector<float>(mesh.vertex_count(), 0.0f);
  for (size_t v = 0; v < mesh.vertex_count(); ++v) {
    const float s = sign[v] != 0.0f ? sign[v] : (mesh.tangent_frames[v].rotation.w < 0.0f ? -1.0f : 1.0f);
    mesh.tangent_frames[v].rotation *= s;
  }
  for (size_t t = 0; t < mesh.triangle_count(); ++t) {
    const int n = negative_pairs(mesh, t);
    ++stats.triangles_by_negative_pairs[n];
    stats.odd_triangles += n % 2;
    const uint32_t* i = &mesh.indices[3 * t];
    const float h = mesh.tangent_frames[i[0]].handedness;
    stats.mixed_handedness_triangles +=
        mesh.tangent_frames[i[1]].handedness != h || mesh.tangent_frames[i[2]].handedness != h;
  }
}

// Step 2, Algorithm 2.2's clones: N == 2: clone the common vertex of the two negative pairs,
// N == 3: clone any vertex, each clone's quaternion negated. One clone per vertex, shared by every
// triangle that needs it.
struct NegatedClones {
  Mesh& mesh;
  std::unordered_map<uint32_t, uint32_t> clone_of;
  std::unordered_map<uint32_t, uint32_t> original_of;  // clone -> the vertex it copies

  uint32_t negated_clone(uint32_t v) {
    auto [it, inserted] = clone_of.try_emplace(v, 0u);
    if (inserted) {
      it->second = append_vertex_copy(mesh, v);
      original_of[it->second] = v;
      mesh.tangent_frames[it->second].rotation = -mesh.tangent_frames[it->second].rotation;
    }
    return it->second;
  }

  // Leaves triangle t with at most one negative pair (N == 2 -> 0, N == 3 -> 1).
  void clone_away(size_t t) {
    uint32_t* i = &mesh.indices[3 * t];
    const int n = negative_pairs(mesh, t);
    if (n == 3) {
      i[0] = negated_clone(i[0]);
    } else if (n == 2) {
      for (int k = 0; k < 3; ++k) {
        // Vertex k is common to the pairs (k, k+1) and (k+2, k) when both are negative.
        if (negative(pair_dot(mesh, i[k], i[(k + 1) % 3])) &&
            negative(pair_dot(mesh, i[(k + 2) % 3], i[k]))) {
          i[k] = negated_clone(i[k]);
          break;
        }
      }
    }
  }
};

// Step 3, Algorithm 2.2's N == 1: the negative edge of each odd triangle is split at its midpoint,
// and so is the same edge in every triangle sharing it. Edges are keyed by welded position so
// that seams are split on both sides.
class EdgeSplits {
 public:
  EdgeSplits(Mesh& mesh, NegatedClones& clones)
      : mesh_(mesh), clones_(clones), weld_(weld_by_position(mesh)) {
    for (uint32_t t = 0; t < mesh_.triangle_count(); ++t) attach(t);
  }

  // Splits until no triangle has a negative pair left (stats.edge_splits counts the edges).
  void split_odd_triangles(HemisphereStats& stats) {
    std::vector<uint32_t> work;
    for (uint32_t t = 0; t < mesh_.triangle_count(); ++t) {
      if (negative_pairs(mesh_, t) == 1) work.push_back(t);
    }
    // Each split fixes at least one odd triangle, so more splits than odd triangles means the
    // arithmetic went wrong; stop with an error instead of subdividing forever.
    const size_t split_limit = 2 * stats.odd_triangles + 16;
    while (!work.empty()) {
      const uint32_t t = work.back();
      work.pop_back();
      if (negative_pairs(mesh_, t) != 1) continue;  // already fixed as a neighbour
      if (stats.edge_splits++ > split_limit) {
        throw Error("mesh '" + mesh_.name + "': hemisphere preprocessing did not converge");
      }
      const uint32_t* i = &mesh_.indices[3 * t];
      int k = 0;
      while (!negative(pair_dot(mesh_, i[k], i[(k + 1) % 3]))) ++k;
      const uint64_t edge = edge_of(i[k], i[(k + 1) % 3]);
      const std::vector<uint32_t> sharing = triangles_on_edge_[edge];
      for (const uint32_t s : sharing) split(s, edge, work);
    }
  }

 private:
  uint64_t edge_of(uint32_t a, uint32_t b) const { return pair_key(weld_[a], weld_[b]); }
  void attach(uint32_t t) {
    const uint32_t* i = &mesh_.indices[3 * t];
    for (int k = 0; k < 3; ++k) triangles_on_edge_[edge_of(i[k], i[(k + 1) % 3])].push_back(t);
  }
  void detach(uint32_t t) {
    const uint32_t* i = &mesh_.indices[3 * t];
    for (int k = 0; k < 3; ++k) {
      auto& list = triangles_on_edge_[edge_of(i[k], i[(k + 1) % 3])];
      list.erase(std::find(list.begin(), list.end(), t));
    }
  }

  // The midpoint of x and y (the ends of `edge` in a triangle whose third vertex is z), made once
  // per vertex pair.
  uint32_t midpoint(uint32_t x, uint32_t y, uint32_t z, uint64_t edge) {
    auto [it, inserted] = midpoint_of_.try_emplace(pair_key(x, y), 0u);
    if (!inserted) return it->second;
    it->second = append_midpoint(mesh_, x, y);
    const quat sum = mesh_.tangent_frames[x].rotation + mesh_.tangent_frames[y].rotation;
    if (glm::length(sum) <= 1e-6f) {
      // q_x == -q_y: take the direction of the third vertex made orthogonal to q_x.
      const quat qx = mesh_.tangent_frames[x].rotation;
      const quat qz = mesh_.tangent_frames[z].rotation;
      const quat orthogonal = qz - glm::dot(qz, qx) * qx;
      if (glm::length(orthogonal) <= 1e-6f) {
        throw Error("mesh '" + mesh_.name +
                    "': opposite quaternions on an edge with no way around");
      }
      mesh_.tangent_frames[it->second].rotation = glm::normalize(orthogonal);
    }
    const auto w =
        welded_midpoint_.try_emplace(edge, static_cast<uint32_t>(weld_.size())).first->second;
    weld_.push_back(w);
    return it->second;
  }

  // Splits triangle s at its `edge` into two; the halves still odd go on `work`.
  void split(uint32_t s, uint64_t edge, std::vector<uint32_t>& work) {
    detach(s);
    uint32_t* j = &mesh_.indices[3 * s];
    int e = 0;
    while (edge_of(j[e], j[(e + 1) % 3]) != edge) ++e;
    const uint32_t x = j[e], y = j[(e + 1) % 3], z = j[(e + 2) % 3];
    const uint32_t m = midpoint(x, y, z, edge);
    j = &mesh_.indices[3 * s];
    j[0] = x, j[1] = m, j[2] = z;
    mesh_.indices.insert(mesh_.indices.end(), {m, y, z});
    const auto child = static_cast<uint32_t>(mesh_.triangle_count() - 1);
    attach(s);
    attach(child);
    for (uint32_t c : {s, child}) {
      // A neighbour whose own negative pair lies elsewhere can leave a child with two negative
      // pairs (its midpoint differs from ours across a seam or a clone): clone those away too.
      if (negative_pairs(mesh_, c) >= 2) {
        detach(c);
        clones_.clone_away(c);
        while (weld_.size() < mesh_.vertex_count()) {
          weld_.push_back(weld_[clones_.original_of.at(
              static_cast<uint32_t>(weld_.size()))]);  // a clone sits where its original does
        }
        attach(c);
      }
      if (negative_pairs(mesh_, c) == 1) work.push_back(c);
    }
  }

  Mesh& mesh_;
  NegatedClones& clones_;
  std::vector<uint32_t> weld_;
  std::unordered_map<uint64_t, std::vector<uint32_t>> triangles_on_edge_;
  std::unordered_map<uint64_t, uint32_t> midpoint_of_;      // by vertex pair
  std::unordered_map<uint64_t, uint32_t> welded_midpoint_;  // by welded edge
};

}  // namespace

int negative_pairs(const Mesh& mesh, size_t t) {
  const uint32_t* i = &mesh.indices[3 * t];
  return int(negative(pair_dot(mesh, i[0], i[1]))) + int(negative(pair_dot(mesh, i[1], i[2]))) +
         int(negative(pair_dot(mesh, i[2], i[0])));
}

size_t count_inconsistent_triangles(const Mesh& mesh) {
  size_t count = 0;
  for (size_t t = 0; t < mesh.triangle_count(); ++t) count += negative_pairs(mesh, t) > 0;
  return count;
}

// Algorithm 2.2 with the steps of hemisphere.h.
HemisphereStats make_hemisphere_consistent(Mesh& mesh, const HemisphereOptions& options) {
  HemisphereStats stats;
  stats.vertices_before = mesh.vertex_count();
  stats.faces_before = mesh.triangle_count();
  remove_degenerate_triangles(mesh, stats);
  apply_signs(mesh, options, stats);
  NegatedClones clones{mesh, {}, {}};
  for (size_t t = 0; t < mesh.triangle_count(); ++t) clones.clone_away(t);
  EdgeSplits(mesh, clones).split_odd_triangles(stats);
  for (size_t t = 0; t < mesh.triangle_count(); ++t) {
    if (negative_pairs(mesh, t) != 0) {
      throw Error("mesh '" + mesh.name + "': triangle " + std::to_string(t) +
                  " still has a negative pair after hemisphere preprocessing");
    }
  }
  stats.cloned_vertices = clones.clone_of.size();
  stats.vertices_after = mesh.vertex_count();
  stats.faces_after = mesh.triangle_count();
  return stats;
}

}  // namespace versor
