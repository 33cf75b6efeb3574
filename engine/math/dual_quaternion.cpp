#include "versor/math/dual_quaternion.h"

#include <cassert>

namespace versor {

namespace {
vec3 translation_of(const DualQuat& dq) {
  // t = 2 * dual * conj(real); its vector part is the translation.
  const quat t = 2.0f * (dq.dual * glm::conjugate(dq.real));
  return vec3(t.x, t.y, t.z);
}
}  // namespace

DualQuat dual_quat_from_spatial(const Spatial& s) {
  DualQuat dq;
  dq.real = s.rotation;
  dq.dual = 0.5f * (quat(0.0f, s.position.x, s.position.y, s.position.z) * s.rotation);
  return dq;
}

Spatial spatial_from_dual_quat(const DualQuat& dq, float scale) {
  Spatial s;
  s.rotation = dq.real;
  s.position = translation_of(dq);
  s.scale = scale;
  return s;
}

vec3 apply(const DualQuat& dq, const vec3& p) {
  return rotate(dq.real, p) + translation_of(dq);
}

vec3 apply_direction(const DualQuat& dq, const vec3& d) {
  return rotate(dq.real, d);
}

DualQuat blend(std::span<const DualQuat> transforms, std::span<const float> weights) {
  assert(!transforms.empty() && transforms.size() == weights.size());
  DualQuat sum{quat(0, 0, 0, 0), quat(0, 0, 0, 0)};
  const quat pivot = transforms[0].real;
  for (size_t i = 0; i < transforms.size(); ++i) {
    const float w = glm::dot(pivot, transforms[i].real) < 0.0f ? -weights[i] : weights[i];
    sum.real += w * transforms[i].real;
    sum.dual += w * transforms[i].dual;
  }
  const float length = glm::length(sum.real);
  assert(length > 0.0f && "blend weights must not sum to zero");
  sum.real /= length;
  sum.dual /= length;
  return sum;
}

}  // namespace versor
