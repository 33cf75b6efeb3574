#include "versor/math/dual_quaternion.h"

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

}  // namespace versor
