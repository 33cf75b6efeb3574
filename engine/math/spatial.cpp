#include "versor/math/spatial.h"

#include <cassert>

#include <glm/gtc/matrix_transform.hpp>

namespace versor {

vec3 Spatial::apply_point(const vec3& p) const {
  return rotate(rotation, p * scale) + position;
}

vec3 Spatial::apply_vector(const vec3& v) const {
  return rotate(rotation, v * scale);
}

vec3 Spatial::apply_direction(const vec3& d) const {
  return rotate(rotation, d);
}

vec3 Spatial::apply_inverse_point(const vec3& p) const {
  return rotate(glm::conjugate(rotation), p - position) / scale;
}

vec3 Spatial::apply_inverse_direction(const vec3& d) const {
  return rotate(glm::conjugate(rotation), d);
}

Spatial combine(const Spatial& outer, const Spatial& inner) {
  Spatial result;
  // Renormalize so that long chains of combinations do not drift off the unit sphere.
  result.rotation = glm::normalize(outer.rotation * inner.rotation);
  result.position = outer.apply_point(inner.position);
  result.scale = outer.scale * inner.scale;
  return result;
}

Spatial inverse(const Spatial& s) {
  assert(s.scale > 0.0f && "a spatial with non-positive scale has no inverse");
  Spatial result;
  result.rotation = glm::conjugate(s.rotation);
  result.scale = 1.0f / s.scale;
  result.position = -rotate(result.rotation, s.position) * result.scale;
  return result;
}

Spatial interpolate(const Spatial& a, const Spatial& b, float t) {
  Spatial result;
  result.rotation = slerp(a.rotation, b.rotation, t);
  result.position = glm::mix(a.position, b.position, t);
  result.scale = glm::mix(a.scale, b.scale, t);
  return result;
}

glm::mat4 to_mat4(const Spatial& s) {
  const glm::mat4 translation = glm::translate(glm::mat4(1.0f), s.position);
  const glm::mat4 rotation = glm::mat4_cast(s.rotation);
  const glm::mat4 scale = glm::scale(glm::mat4(1.0f), vec3(s.scale));
  return translation * rotation * scale;
}

}  // namespace versor
