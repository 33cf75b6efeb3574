#include "versor/geometry/tangent_generation.h"

#include <cmath>
#include <cstring>
#include <unordered_map>

#include "versor/math/tangent_frame.h"

namespace versor {

namespace {

// Pools corners the way MikkTSpace welds vertices: identical position, normal and UV, and the
// same orientation.
struct CornerKey {
  float values[8];
  bool orientation_preserving;
  bool operator==(const CornerKey& o) const {
    return std::memcmp(values, o.values, sizeof(values)) == 0 &&
           orientation_preserving == o.orientation_preserving;
  }
};

struct CornerKeyHash {
  size_t operator()(const CornerKey& k) const {
    uint64_t h = k.orientation_preserving ? 0x9e3779b97f4a7c15ull : 1469598103934665603ull;
    uint32_t bits[8];
    std::memcpy(bits, k.values, sizeof(bits));
    for (uint32_t b : bits) h = (h ^ b) * 1099511628211ull;
    return static_cast<size_t>(h);
  }
};

vec3 project_to_plane(const vec3& v, const vec3& n) {
  return v - n * glm::dot(n, v);
}

vec3 safe_normalize(const vec3& v) {
  const float length = glm::length(v);
  return length > 1e-20f ? v / length : vec3(0.0f);
}

}  // namespace

GeneratedTangents generate_tangents(const std::vector<vec3>& positions,
                                    const std::vector<vec3>& normals, const std::vector<vec2>& uvs,
                                    const std::vector<uint32_t>& indices) {
  struct Group {
    uint32_t source;
    vec3 sum{0.0f};
    bool orientation_preserving;
  };
  std::vector<Group> groups;
  std::unordered_map<CornerKey, uint32_t, CornerKeyHash> group_of;
  // Corners pool their tangents per group, but each output vertex is one input vertex with one
  // orientation: vertices that agree on position, normal and UV keep their other attributes.
  struct Output {
    uint32_t source;
    uint32_t group;
  };
  std::vector<Output> outputs;
  std::unordered_map<uint64_t, uint32_t> output_of;  // (input vertex, orientation) -> output
  GeneratedTangents result;
  result.indices.resize(indices.size());

  // Triangles with zero UV area give no tangent; like MikkTSpace they join whatever group their
  // vertices have, so they go second.
  for (int pass = 0; pass < 2; ++pass) {
    for (size_t t = 0; t + 2 < indices.size(); t += 3) {
      const uint32_t i[3] = {indices[t], indices[t + 1], indices[t + 2]};
      const vec3 d1 = positions[i[1]] - positions[i[0]], d2 = positions[i[2]] - positions[i[0]];
      const vec2 t21 = uvs[i[1]] - uvs[i[0]], t31 = uvs[i[2]] - uvs[i[0]];
      const float signed_area = t21.x * t31.y - t21.y * t31.x;
      const bool degenerate = !(std::abs(signed_area) > 0.0f);
      if (degenerate != (pass == 1)) continue;
      const bool preserving = signed_area > 0.0f;
      // dP/du up to the factor 1 / signed_area; its sign makes the direction that of growing u.
      const vec3 face_tangent =
          safe_normalize((t31.y * d1 - t21.y * d2) * (preserving ? 1.0f : -1.0f));
      for (int k = 0; k < 3; ++k) {
        const uint32_t v = i[k];
        const vec3 n = normals[v];
        CornerKey key{};
        std::memcpy(key.values, &positions[v], sizeof(vec3));
        std::memcpy(key.values + 3, &n, sizeof(vec3));
        std::memcpy(key.values + 6, &uvs[v], sizeof(vec2));
        key.orientation_preserving = degenerate ? true : preserving;
        auto found = group_of.find(key);
        if (degenerate && found == group_of.end()) {
          key.orientation_preserving = false;
          found = group_of.find(key);
          if (found == group_of.end()) key.orientation_preserving = true;
        }
        auto [it, inserted] = group_of.try_emplace(key, static_cast<uint32_t>(groups.size()));
        if (inserted) groups.push_back(Group{v, vec3(0.0f), key.orientation_preserving});
        const uint64_t output_key = (uint64_t(v) << 1) | (key.orientation_preserving ? 1u : 0u);
        auto [out, added] =
            output_of.try_emplace(output_key, static_cast<uint32_t>(outputs.size()));
        if (added) outputs.push_back(Output{v, it->second});
        result.indices[t + k] = out->second;
        if (degenerate) continue;
        // Corner angle between the edges projected into the tangent plane of n.
        const vec3 e1 =
            safe_normalize(project_to_plane(positions[i[(k + 1) % 3]] - positions[v], n));
        const vec3 e2 =
            safe_normalize(project_to_plane(positions[i[(k + 2) % 3]] - positions[v], n));
        const float angle = std::acos(glm::clamp(glm::dot(e1, e2), -1.0f, 1.0f));
        groups[it->second].sum += angle * safe_normalize(project_to_plane(face_tangent, n));
      }
    }
  }

  std::vector<vec3> group_tangent(groups.size());
  std::vector<bool> group_degenerate(groups.size(), false);
  for (size_t g = 0; g < groups.size(); ++g) {
    const vec3 n = normals[groups[g].source];
    group_tangent[g] = safe_normalize(project_to_plane(groups[g].sum, n));
    group_degenerate[g] = glm::length(group_tangent[g]) < 0.5f;
  }
  result.source_vertex.reserve(outputs.size());
  result.tangents.reserve(outputs.size());
  for (const Output& o : outputs) {
    const vec3 n = normals[o.source];
    vec3 tangent = safe_normalize(project_to_plane(group_tangent[o.group], n));
    if (group_degenerate[o.group] || glm::length(tangent) < 0.5f) {
      // No UV gradient reached this vertex (degenerate UVs): any tangent keeps lighting working.
      tangent = tangent_frame_from_normal(n).tangent();
      ++result.degenerate_vertices;
    }
    result.source_vertex.push_back(o.source);
    // glTF: v runs down the image while a normal map's +y points up it, so the bitangent is
    // -dP/dv and the sign is the opposite of the UV-area orientation.
    result.tangents.push_back(vec4(tangent, groups[o.group].orientation_preserving ? -1.0f : 1.0f));
  }
  return result;
}

FlatNormals flat_normals(const std::vector<vec3>& positions, const std::vector<uint32_t>& indices) {
  FlatNormals result;
  for (size_t t = 0; t + 2 < indices.size(); t += 3) {
    const vec3 a = positions[indices[t]], b = positions[indices[t + 1]],
               c = positions[indices[t + 2]];
    vec3 n = glm::cross(b - a, c - a);
    const float length = glm::length(n);
    if (length > 0.0f && std::isfinite(length)) {
      n /= length;
    } else {
      n = vec3(0, 0, 1);
      ++result.degenerate_triangles;
    }
    for (int k = 0; k < 3; ++k) {
      result.source_vertex.push_back(indices[t + k]);
      result.normals.push_back(n);
      result.indices.push_back(static_cast<uint32_t>(result.indices.size()));
    }
  }
  return result;
}

}  // namespace versor
