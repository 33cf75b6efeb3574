#include "versor/scene/posed_bounds.h"

#include <algorithm>
#include <limits>

namespace versor {

namespace {

constexpr Bounds kEmpty{vec3(std::numeric_limits<float>::max()),
                        vec3(-std::numeric_limits<float>::max())};

void grow(Bounds& b, const vec3& p) {
  b.min = glm::min(b.min, p);
  b.max = glm::max(b.max, p);
}

void grow(Bounds& b, const Bounds& other) {
  b.min = glm::min(b.min, other.min);
  b.max = glm::max(b.max, other.max);
}

// The box `b` moved by `s`, as a box.
Bounds moved(const Bounds& b, const Spatial& s) {
  Bounds out = kEmpty;
  for (int k = 0; k < 8; ++k)
    grow(out, s.apply_point(vec3(k & 1 ? b.max.x : b.min.x, k & 2 ? b.max.y : b.min.y,
                                 k & 4 ? b.max.z : b.min.z)));
  return out;
}

void add_influences(PoseBoundsBasis& basis, const Mesh& mesh, const InfluenceSet& set) {
  for (size_t v = 0; v < set.joints.size(); ++v) {
    for (int k = 0; k < 4; ++k) {
      if (!(set.weights[v][k] > 0.0f)) continue;
      const size_t j = set.joints[v][k];
      if (j >= basis.joints.size()) basis.joints.resize(j + 1, kEmpty);
      grow(basis.joints[j], mesh.positions[v]);
    }
  }
}

}  // namespace

PoseBoundsBasis pose_bounds_basis(const Mesh& mesh) {
  PoseBoundsBasis basis;
  basis.rest = bounds(mesh);
  for (const InfluenceSet& set : mesh.influences) add_influences(basis, mesh, set);
  for (const MorphTarget& target : mesh.targets) {
    Bounds offsets{vec3(0.0f), vec3(0.0f)};
    for (const vec3& d : target.positions) grow(offsets, d);
    basis.target_offsets.push_back(offsets);
  }
  return basis;
}

Bounds posed_bounds(const PoseBoundsBasis& basis, const Scene& scene, const Instance& instance) {
  // Morph offsets first, in mesh space: each target adds weight x its offsets.
  const std::vector<float>& weights = morph_weights(scene, instance);
  vec3 grow_min(0.0f), grow_max(0.0f);
  for (size_t t = 0; t < basis.target_offsets.size() && t < weights.size(); ++t) {
    const vec3 a = weights[t] * basis.target_offsets[t].min;
    const vec3 b = weights[t] * basis.target_offsets[t].max;
    grow_min += glm::min(a, b);
    grow_max += glm::max(a, b);
  }
  const auto morphed = [&](const Bounds& b) { return Bounds{b.min + grow_min, b.max + grow_max}; };

  Bounds out = kEmpty;
  if (instance.skin >= 0) {
    const std::vector<Spatial> bones = bone_spatials(scene, scene.skins[size_t(instance.skin)]);
    float largest = 0.0f;
    for (size_t j = 0; j < basis.joints.size() && j < bones.size(); ++j) {
      if (basis.joints[j].min.x > basis.joints[j].max.x) continue;  // moves no vertex
      const Bounds box = moved(morphed(basis.joints[j]), bones[j]);
      largest = std::max(largest, glm::length(box.max - box.min));
      grow(out, box);
    }
    if (out.min.x > out.max.x) return moved(morphed(basis.rest), instance.node_to_world);
    const vec3 margin(0.25f * largest);
    return {out.min - margin, out.max + margin};
  }
  for (size_t c = 0; c < instance.copy_count(); ++c)
    grow(out, moved(morphed(basis.rest), instance.copy_to_world(c)));
  return out;
}

}  // namespace versor
