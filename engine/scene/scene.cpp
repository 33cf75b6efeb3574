#include "versor/scene/scene.h"

#include <algorithm>
#include <cmath>

#include "versor/error.h"

namespace versor {

bool mirrors(const NodeTransform& transform) {
  // Sign bits, so that a vanishing axis keeps the side it vanished from (-0 included).
  return std::signbit(transform.scale.x) !=
         (std::signbit(transform.scale.y) != std::signbit(transform.scale.z));
}

SignedSpatial spatial_from(const NodeTransform& t) {
  vec3 sign(std::signbit(t.scale.x) ? -1.0f : 1.0f, std::signbit(t.scale.y) ? -1.0f : 1.0f,
            std::signbit(t.scale.z) ? -1.0f : 1.0f);
  SignedSpatial out;
  out.mirrors = sign.x * sign.y * sign.z < 0.0f;
  if (out.mirrors) sign.x = -sign.x;
  quat half_turn(1.0f, 0.0f, 0.0f, 0.0f);  // diag(sign) as a rotation
  if (sign.y < 0.0f && sign.z < 0.0f) half_turn = quat(0.0f, 1.0f, 0.0f, 0.0f);
  if (sign.x < 0.0f && sign.z < 0.0f) half_turn = quat(0.0f, 0.0f, 1.0f, 0.0f);
  if (sign.x < 0.0f && sign.y < 0.0f) half_turn = quat(0.0f, 0.0f, 0.0f, 1.0f);
  const vec3 s = glm::abs(t.scale);
  out.spatial = Spatial{glm::normalize(t.rotation * half_turn), t.translation,
                        std::max(std::cbrt(s.x * s.y * s.z), kSmallestScale)};
  return out;
}

Spatial reflected_x(const Spatial& s) {
  return Spatial{quat(s.rotation.w, s.rotation.x, -s.rotation.y, -s.rotation.z),
                 vec3(-s.position.x, s.position.y, s.position.z), s.scale};
}

const std::vector<float>& morph_weights(const Scene& scene, const Instance& instance) {
  return instance.node >= 0 ? scene.nodes[size_t(instance.node)].weights
                            : scene.meshes[instance.mesh].target_weights;
}

std::vector<Spatial> bone_spatials(const Scene& scene, const Skin& skin) {
  std::vector<Spatial> bones(skin.joints.size());
  for (size_t j = 0; j < skin.joints.size(); ++j)
    bones[j] = scene.nodes[size_t(skin.joints[j])].world;
  combine_each(bones, skin.inverse_bind, bones);
  return bones;
}

}  // namespace versor
