#include "versor/geometry/mesh.h"

#include <algorithm>
#include <array>
#include <cassert>
#include <cmath>
#include <utility>

#include "versor/error.h"

namespace versor {

namespace {

bool finite(float x) {
  return std::isfinite(x);
}

template <class T>
void copy_back(std::vector<T>& values, uint32_t v) {
  if (!values.empty()) values.push_back(values[v]);
}

template <class T>
void insert_all(std::vector<T>& to, const std::vector<T>& from) {
  to.insert(to.end(), from.begin(), from.end());
}

// Skin influences of both ends, half weight each, merged per joint. With two sets (eight
// influences) the merged list is split back into the largest four and the next four.
void merge_influences(Mesh& mesh, uint32_t a, uint32_t b) {
  std::vector<std::pair<uint16_t, float>> merged;
  const auto add = [&](const u16vec4& joints, const vec4& weights) {
    for (int i = 0; i < 4; ++i) {
      if (weights[i] <= 0.0f) continue;
      auto it =
          std::find_if(merged.begin(), merged.end(), [&](auto& p) { return p.first == joints[i]; });
      if (it == merged.end()) {
        merged.push_back({joints[i], 0.5f * weights[i]});
      } else {
        it->second += 0.5f * weights[i];
      }
    }
  };
  const size_t sets = mesh.influence_set_count();
  for (uint32_t v : {a, b}) {
    for (size_t set = 0; set < sets; ++set)
      add(mesh.influences[set].joints[v], mesh.influences[set].weights[v]);
  }
  std::stable_sort(merged.begin(), merged.end(),
                   [](auto& x, auto& y) { return x.second > y.second; });
  if (merged.size() > 4 * sets) merged.resize(4 * sets);
  float total = 0.0f;
  for (auto& p : merged) total += p.second;
  for (size_t set = 0; set < sets; ++set) {
    u16vec4 joints(0);
    vec4 weights(0.0f);
    for (size_t i = 4 * set; i < std::min(merged.size(), 4 * set + 4); ++i) {
      joints[int(i % 4)] = merged[i].first;
      weights[int(i % 4)] = total > 0.0f ? merged[i].second / total : 0.0f;
    }
    mesh.influences[set].joints.push_back(joints);
    mesh.influences[set].weights.push_back(weights);
  }
}

}  // namespace

std::string vertex_stream_name(VertexStream s) {
  static constexpr const char* kNames[] = {
      "POSITION",   "tangent frame",    "TEXCOORD_0",       "TEXCOORD_1", "TEXCOORD_2",
      "TEXCOORD_3", "COLOR_0",          "JOINTS_0",         "WEIGHTS_0",  "JOINTS_1",
      "WEIGHTS_1",  "reference NORMAL", "reference TANGENT"};
  static_assert(std::size(kNames) == size_t(VertexStream::reference_tangent) + 1,
                "one name per stream (kUvSetCount TEXCOORD_n, kInfluenceSetCount JOINTS_n and "
                "WEIGHTS_n)");
  return kNames[size_t(s)];
}

size_t Mesh::influence_set_count() const {
  size_t sets = 0;
  while (sets < kInfluenceSetCount && !influences[sets].joints.empty()) ++sets;
  return sets;
}

void validate(const Mesh& mesh) {
  const std::string where = "mesh '" + mesh.name + "': ";
  const size_t n = mesh.positions.size();
  for_each_vertex_stream(
      [&](VertexStream stream, const auto& values) {
        if (values.size() == n || (values.empty() && !stream_always_present(stream))) return;
        throw Error(where + "attribute counts differ: " + std::to_string(values.size()) + " " +
                    vertex_stream_name(stream) + " values for " + std::to_string(n) + " positions");
      },
      mesh);
  for (size_t set = 0; set < kInfluenceSetCount; ++set) {
    const InfluenceSet& influences = mesh.influences[set];
    if (influences.weights.size() != influences.joints.size())
      throw Error(where + "joint and weight counts differ");
    if (set > 0 && !influences.joints.empty() && mesh.influences[set - 1].joints.empty())
      throw Error(where + "has JOINTS_" + std::to_string(set) + " without JOINTS_" +
                  std::to_string(set - 1));
  }
  if (mesh.target_weights.size() != mesh.targets.size())
    throw Error(where + std::to_string(mesh.targets.size()) + " morph targets but " +
                std::to_string(mesh.target_weights.size()) + " weights");
  for (size_t k = 0; k < mesh.targets.size(); ++k) {
    const MorphTarget& target = mesh.targets[k];
    const std::string at = "morph target " + std::to_string(k) + " ";
    for_each_target_stream(
        [&](const char* name, const std::vector<vec3>& deltas) {
          if (!deltas.empty() && deltas.size() != n)
            throw Error(where + "has " + std::to_string(deltas.size()) + " " + at + name +
                        " deltas for " + std::to_string(n) + " vertices");
          for (const vec3& d : deltas) {
            if (!finite(d.x) || !finite(d.y) || !finite(d.z))
              throw Error(where + at + "has a delta that is not finite");
          }
        },
        target);
    if (!std::isfinite(mesh.target_weights[k]))
      throw Error(where + at + "has a weight that is not finite");
  }
  if (mesh.indices.empty()) throw Error(where + "has no triangles");
  if (mesh.indices.size() % 3 != 0) {
    throw Error(where + "index count " + std::to_string(mesh.indices.size()) +
                " is not a multiple of 3");
  }
  for (size_t i = 0; i < mesh.indices.size(); ++i) {
    if (mesh.indices[i] >= n) {
      throw Error(where + "index " + std::to_string(i) + " is " + std::to_string(mesh.indices[i]) +
                  ", out of range for " + std::to_string(n) + " vertices");
    }
  }
  for (size_t v = 0; v < n; ++v) {
    const vec3& p = mesh.positions[v];
    const vec2& uv = mesh.uv_sets[0][v];
    const TangentFrame& f = mesh.tangent_frames[v];
    if (!finite(p.x) || !finite(p.y) || !finite(p.z)) {
      throw Error(where + "vertex " + std::to_string(v) + " has a position that is not finite");
    }
    if (!finite(uv.x) || !finite(uv.y)) {
      throw Error(where + "vertex " + std::to_string(v) + " has a UV that is not finite");
    }
    for (size_t set = 1; set < kUvSetCount; ++set) {
      const std::vector<vec2>& values = mesh.uv_sets[set];
      if (!values.empty() && !(finite(values[v].x) && finite(values[v].y))) {
        throw Error(where + "vertex " + std::to_string(v) + " has a " + uv_set_name(set) +
                    " that is not finite");
      }
    }
    if (!mesh.colors.empty() && !(finite(mesh.colors[v].x) && finite(mesh.colors[v].y) &&
                                  finite(mesh.colors[v].z) && finite(mesh.colors[v].w))) {
      throw Error(where + "vertex " + std::to_string(v) + " has a COLOR_0 that is not finite");
    }
    if (!mesh.reference_normals.empty()) {
      const vec3& normal = mesh.reference_normals[v];
      if (!(finite(normal.x) && finite(normal.y) && finite(normal.z)) ||
          !(glm::length(normal) > 0.0f)) {
        throw Error(where + "vertex " + std::to_string(v) +
                    " has a reference normal that is not a finite direction");
      }
    }
    if (!mesh.reference_tangents.empty()) {
      const vec4& t = mesh.reference_tangents[v];
      if (!(finite(t.x) && finite(t.y) && finite(t.z) && finite(t.w))) {
        throw Error(where + "vertex " + std::to_string(v) +
                    " has a reference tangent that is not finite");
      }
    }
    for (const InfluenceSet& set : mesh.influences) {
      if (set.weights.empty()) continue;
      const vec4& w = set.weights[v];
      if (!(finite(w.x) && finite(w.y) && finite(w.z) && finite(w.w))) {
        throw Error(where + "vertex " + std::to_string(v) +
                    " has a skin weight that is not finite");
      }
    }
    const float length = glm::length(f.rotation);
    if (!(std::abs(length - 1.0f) < 1e-3f)) {
      throw Error(where + "vertex " + std::to_string(v) + " has a frame quaternion of length " +
                  std::to_string(length));
    }
    if (f.handedness != 1.0f && f.handedness != -1.0f) {
      throw Error(where + "vertex " + std::to_string(v) + " has handedness " +
                  std::to_string(f.handedness));
    }
  }
}

Bounds bounds(const Mesh& mesh) {
  if (mesh.positions.empty()) throw Error("mesh '" + mesh.name + "' has no vertices to bound");
  Bounds b{mesh.positions[0], mesh.positions[0]};
  for (const vec3& p : mesh.positions) {
    b.min = glm::min(b.min, p);
    b.max = glm::max(b.max, p);
  }
  return b;
}

void append(Mesh& mesh, const Mesh& part) {
  const auto offset = static_cast<uint32_t>(mesh.positions.size());
  for_each_vertex_stream(
      [](VertexStream, auto& to, const auto& from) {
        assert(to.empty() == from.empty());
        insert_all(to, from);
      },
      mesh, part);
  assert(mesh.targets.size() == part.targets.size());
  for (size_t k = 0; k < mesh.targets.size(); ++k)
    for_each_target_stream([](const char*, auto& to, const auto& from) { insert_all(to, from); },
                           mesh.targets[k], part.targets[k]);
  for (uint32_t index : part.indices) mesh.indices.push_back(index + offset);
}

uint32_t append_vertex_copy(Mesh& mesh, uint32_t v) {
  const auto index = static_cast<uint32_t>(mesh.positions.size());
  for_each_vertex_stream([v](VertexStream, auto& values) { copy_back(values, v); }, mesh);
  for (MorphTarget& target : mesh.targets)
    for_each_target_stream([v](const char*, auto& deltas) { copy_back(deltas, v); }, target);
  return index;
}

uint32_t append_midpoint(Mesh& mesh, uint32_t a, uint32_t b) {
  const auto index = static_cast<uint32_t>(mesh.positions.size());
  // (p_a + p_b) is exactly commutative in IEEE arithmetic: every triangle sharing the edge gets
  // bit-identical midpoints, whichever end it lists first.
  mesh.positions.push_back((mesh.positions[a] + mesh.positions[b]) * 0.5f);
  const quat sum = mesh.tangent_frames[a].rotation + mesh.tangent_frames[b].rotation;
  const float length = glm::length(sum);
  mesh.tangent_frames.push_back(
      TangentFrame{length > 1e-6f ? sum / length : mesh.tangent_frames[a].rotation,
                   mesh.tangent_frames[a].handedness});
  for (std::vector<vec2>& uvs : mesh.uv_sets)
    if (!uvs.empty()) uvs.push_back((uvs[a] + uvs[b]) * 0.5f);
  if (!mesh.colors.empty()) mesh.colors.push_back((mesh.colors[a] + mesh.colors[b]) * 0.5f);
  if (mesh.skinned()) merge_influences(mesh, a, b);
  if (!mesh.reference_normals.empty()) {
    const vec3 n = mesh.reference_normals[a] + mesh.reference_normals[b];
    mesh.reference_normals.push_back(glm::length(n) > 1e-6f ? glm::normalize(n)
                                                            : mesh.reference_normals[a]);
  }
  if (!mesh.reference_tangents.empty()) {
    const vec3 t = vec3(mesh.reference_tangents[a]) + vec3(mesh.reference_tangents[b]);
    mesh.reference_tangents.push_back(
        vec4(glm::length(t) > 0.0f ? glm::normalize(t) : vec3(mesh.reference_tangents[a]),
             mesh.reference_tangents[a].w));
  }
  // A split edge's new vertex moves half as each end does (the deltas are linear in position).
  for (MorphTarget& target : mesh.targets) {
    for (std::vector<vec3>* deltas : {&target.positions, &target.normals, &target.tangents}) {
      if (!deltas->empty()) deltas->push_back(((*deltas)[a] + (*deltas)[b]) * 0.5f);
    }
  }
  return index;
}

void flip_winding(Mesh& mesh) {
  for (size_t t = 0; t + 2 < mesh.indices.size(); t += 3)
    std::swap(mesh.indices[t + 1], mesh.indices[t + 2]);
}

}  // namespace versor

namespace versor {

Mesh mirrored_x(const Mesh& mesh) {
  Mesh result = mesh;
  result.name = mesh.name + " (mirrored)";
  for (vec3& p : result.positions) p.x = -p.x;
  for (TangentFrame& f : result.tangent_frames) {
    // With F = diag(-1, 1, 1) the mirrored frame's matrix is F M F = Rx M Rx (Rx: half turn about
    // x), so its quaternion is q conjugated by that half turn: (w, x, -y, -z). It is a 4D
    // isometry: dot products between frames, hence the hemisphere property, are unchanged.
    f.rotation = quat(f.rotation.w, f.rotation.x, -f.rotation.y, -f.rotation.z);
    f.handedness = -f.handedness;
  }
  // The reference frame reflects the same way: N and T reflected, and w flips (glTF's
  // B = cross(N, T) * w, and a reflection reverses a cross product).
  for (vec3& n : result.reference_normals) n.x = -n.x;
  for (vec4& t : result.reference_tangents) t = vec4(-t.x, t.y, t.z, -t.w);
  for (MorphTarget& target : result.targets) {
    for (std::vector<vec3>* deltas : {&target.positions, &target.normals, &target.tangents}) {
      for (vec3& d : *deltas) d.x = -d.x;
    }
  }
  flip_winding(result);
  return result;
}

ReferenceVectors reference_vectors(const Mesh& mesh, size_t v) {
  if (!mesh.reference_normals.empty() && !mesh.reference_tangents.empty())
    return ReferenceVectors{mesh.reference_normals[v], mesh.reference_tangents[v]};
  const TangentBasis basis = basis_from_tangent_frame(mesh.tangent_frames[v]);
  return ReferenceVectors{basis.normal, vec4(basis.tangent, mesh.tangent_frames[v].handedness)};
}

}  // namespace versor
