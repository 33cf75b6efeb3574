#include "versor/geometry/skinning.h"
#include "versor/error.h"

#include <array>
#include <cassert>

#include "versor/math/dual_quaternion.h"

namespace versor {

namespace {

struct Influences {
  std::array<uint32_t, 4 * kInfluenceSetCount> joints{};
  std::array<float, 4 * kInfluenceSetCount> weights{};
  int count = 0;
  float sum = 0.0f;
};

Influences influences(const Mesh& mesh, size_t v) {
  Influences in;
  const auto add = [&](const u16vec4& j, const vec4& w) {
    for (int k = 0; k < 4; ++k) {
      if (!(w[k] > 0.0f)) continue;
      in.joints[size_t(in.count)] = j[k];
      in.weights[size_t(in.count)] = w[k];
      in.sum += w[k];
      ++in.count;
    }
  };
  for (const InfluenceSet& set : mesh.influences)
    if (!set.joints.empty()) add(set.joints[v], set.weights[v]);
  return in;
}

// A vertex naming a bone the caller did not pass would be read past the end of the bones.
[[noreturn]] void throw_bad_joint(const Mesh& mesh, size_t vertex, size_t joint, size_t bones) {
  throw Error("mesh '" + mesh.name + "': vertex " + std::to_string(vertex) + " names joint " +
              std::to_string(joint) + " of " + std::to_string(bones) + " bones");
}

}  // namespace

DualQuatSkinned skin_dual_quaternion(const Mesh& mesh, std::span<const Spatial> bones) {
  assert(mesh.skinned());
  std::vector<DualQuat> bone_dqs;
  for (const Spatial& b : bones) {
    // On the identity's side (w >= 0), as the GPU pass takes them: neighbouring vertices then blend
    // to quaternions of one sign and their frames stay in one 4D hemisphere.
    DualQuat dq = dual_quat_from_spatial(b);
    if (dq.real.w < 0.0f) dq = DualQuat{-dq.real, -dq.dual};
    bone_dqs.push_back(dq);
  }
  DualQuatSkinned out;
  out.positions.resize(mesh.vertex_count());
  out.tangent_frames.resize(mesh.vertex_count());
  for (size_t v = 0; v < mesh.vertex_count(); ++v) {
    const Influences in = influences(mesh, v);
    if (in.count == 0 || !(in.sum > 0.0f)) {
      out.positions[v] = mesh.positions[v];
      out.tangent_frames[v] = mesh.tangent_frames[v];
      continue;
    }
    std::array<DualQuat, 4 * kInfluenceSetCount> dqs;
    std::array<float, 4 * kInfluenceSetCount> weights{};
    float scale = 0.0f;
    for (int k = 0; k < in.count; ++k) {
      if (in.joints[size_t(k)] >= bones.size())
        throw_bad_joint(mesh, v, in.joints[size_t(k)], bones.size());
      dqs[size_t(k)] = bone_dqs[in.joints[size_t(k)]];
      weights[size_t(k)] = in.weights[size_t(k)] / in.sum;
      scale += weights[size_t(k)] * bones[in.joints[size_t(k)]].scale;
    }
    const DualQuat blended = blend(std::span<const DualQuat>(dqs.data(), size_t(in.count)),
                                   std::span<const float>(weights.data(), size_t(in.count)));
    out.positions[v] = apply(blended, mesh.positions[v] * scale);
    out.tangent_frames[v] =
        TangentFrame{multiply(mesh.tangent_frames[v].rotation, glm::conjugate(blended.real)),
                     mesh.tangent_frames[v].handedness};
  }
  return out;
}

LinearSkinned skin_linear(const Mesh& mesh, std::span<const glm::mat4> bones) {
  assert(mesh.skinned());
  LinearSkinned out;
  out.positions.resize(mesh.vertex_count());
  out.normals.resize(mesh.vertex_count());
  out.tangents.resize(mesh.vertex_count());
  for (size_t v = 0; v < mesh.vertex_count(); ++v) {
    const Influences in = influences(mesh, v);
    glm::mat4 m(1.0f);
    if (in.count > 0 && in.sum > 0.0f) {
      m = glm::mat4(0.0f);
      for (int k = 0; k < in.count; ++k) {
        if (in.joints[size_t(k)] >= bones.size())
          throw_bad_joint(mesh, v, in.joints[size_t(k)], bones.size());
        m += (in.weights[size_t(k)] / in.sum) * bones[in.joints[size_t(k)]];
      }
    }
    const ReferenceVectors r = reference_vectors(mesh, v);
    out.positions[v] = vec3(m * vec4(mesh.positions[v], 1.0f));
    out.normals[v] = glm::normalize(glm::transpose(glm::inverse(glm::mat3(m))) * r.normal);
    out.tangents[v] = vec4(glm::normalize(glm::mat3(m) * vec3(r.tangent)), r.tangent.w);
  }
  return out;
}

}  // namespace versor
