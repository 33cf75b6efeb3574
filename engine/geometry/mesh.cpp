#include "versor/geometry/mesh.h"

#include <cassert>
#include <cmath>

#include "versor/error.h"

namespace versor {

namespace {
bool finite(float x) {
  return std::isfinite(x);
}
}  // namespace

void validate(const Mesh& mesh) {
  const std::string where = "mesh '" + mesh.name + "': ";
  const size_t n = mesh.positions.size();
  if (mesh.frames.size() != n || mesh.uvs.size() != n) {
    throw Error(where + "attribute counts differ (" + std::to_string(n) + " positions, " +
                std::to_string(mesh.frames.size()) + " frames, " + std::to_string(mesh.uvs.size()) +
                " UVs)");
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
    const vec2& uv = mesh.uvs[v];
    const TangentFrame& f = mesh.frames[v];
    if (!finite(p.x) || !finite(p.y) || !finite(p.z)) {
      throw Error(where + "vertex " + std::to_string(v) + " has a position that is not finite");
    }
    if (!finite(uv.x) || !finite(uv.y)) {
      throw Error(where + "vertex " + std::to_string(v) + " has a UV that is not finite");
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
  assert(!mesh.positions.empty());
  Bounds b{mesh.positions[0], mesh.positions[0]};
  for (const vec3& p : mesh.positions) {
    b.min = glm::min(b.min, p);
    b.max = glm::max(b.max, p);
  }
  return b;
}

void append(Mesh& mesh, const Mesh& part) {
  const auto offset = static_cast<uint32_t>(mesh.positions.size());
  mesh.positions.insert(mesh.positions.end(), part.positions.begin(), part.positions.end());
  mesh.frames.insert(mesh.frames.end(), part.frames.begin(), part.frames.end());
  mesh.uvs.insert(mesh.uvs.end(), part.uvs.begin(), part.uvs.end());
  for (uint32_t index : part.indices) mesh.indices.push_back(index + offset);
}

}  // namespace versor
