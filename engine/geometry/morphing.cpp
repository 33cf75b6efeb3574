#include "versor/geometry/morphing.h"

#include <cassert>

#include "versor/error.h"

namespace versor {

namespace {

vec3 delta_sum(const Mesh& mesh, std::span<const float> weights, size_t v,
               std::vector<vec3> MorphTarget::*deltas) {
  vec3 sum(0.0f);
  for (size_t k = 0; k < mesh.targets.size(); ++k) {
    const std::vector<vec3>& d = mesh.targets[k].*deltas;
    if (!d.empty() && weights[k] != 0.0f) sum += weights[k] * d[v];
  }
  return sum;
}

}  // namespace

Morphed morph(const Mesh& mesh, std::span<const float> weights, MorphSign sign) {
  assert(weights.size() == mesh.targets.size());
  Morphed out;
  const size_t n = mesh.vertex_count();
  out.positions.resize(n);
  out.tangent_frames.resize(n);
  out.normals.resize(n);
  out.tangents.resize(n);
  for (size_t v = 0; v < n; ++v) {
    out.positions[v] = mesh.positions[v] + delta_sum(mesh, weights, v, &MorphTarget::positions);
    const vec3 dn = delta_sum(mesh, weights, v, &MorphTarget::normals);
    const vec3 dt = delta_sum(mesh, weights, v, &MorphTarget::tangents);
    const TangentFrame& base = mesh.tangent_frames[v];
    TangentFrame frame = base;
    try {
      frame = tangent_frame_from_normal_tangent(base.normal() + dn, base.tangent() + dt,
                                                base.handedness);
    } catch (const Error&) {
      // The morphed tangent lies along the morphed normal: keep the base tangent.
      frame =
          tangent_frame_from_normal_tangent(base.normal() + dn, base.tangent(), base.handedness);
    }
    const bool flip = sign == MorphSign::follow_base
                          ? glm::dot(frame.rotation, base.rotation) < 0.0f
                          : frame.rotation.w < 0.0f;
    if (flip) frame.rotation = -frame.rotation;
    out.tangent_frames[v] = frame;
    const ReferenceVectors r = reference_vectors(mesh, v);
    out.normals[v] = glm::normalize(r.normal + dn);
    out.tangents[v] = vec4(vec3(r.tangent) + dt, r.tangent.w);
  }
  return out;
}

size_t triangles_with_negative_pairs(const Mesh& mesh, std::span<const TangentFrame> frames) {
  size_t count = 0;
  for (size_t t = 0; t + 2 < mesh.indices.size(); t += 3) {
    const quat a = frames[mesh.indices[t]].rotation, b = frames[mesh.indices[t + 1]].rotation,
               c = frames[mesh.indices[t + 2]].rotation;
    count += glm::dot(a, b) < 0.0f || glm::dot(b, c) < 0.0f || glm::dot(a, c) < 0.0f;
  }
  return count;
}

}  // namespace versor
